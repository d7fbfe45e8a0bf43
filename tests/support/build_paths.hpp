// SPDX-License-Identifier: Apache-2.0
// Where the build tree is, found from the running test binary (BUILD/tests/<area>/<binary>), so
// that no test is compiled with a build-folder path in it: the build folders of one checkout
// (build/, build-nomujoco/) then compile the tests alike and share compiler-cache objects.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace pawprint::test {

inline std::filesystem::path build_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("build_dir: cannot read /proc/self/exe: " + ec.message());
  return exe.parent_path().parent_path().parent_path();
}

/// The `pawprint` tool of the same build (the test targets depend on it).
inline std::filesystem::path tool_path() { return build_dir() / "pawprint"; }

}  // namespace pawprint::test
