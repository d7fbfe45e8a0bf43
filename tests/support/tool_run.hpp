// SPDX-License-Identifier: Apache-2.0
// Runs the `pawprint` tool as a user would, for the tests of its subcommands. The test target
// depends on the `pawprint` target; the tool is the build's own (build_paths.hpp).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "build_paths.hpp"

namespace pawprint::test {

/// What became of standard error.
enum class Stderr {
  discard,  ///< dropped (the tests read stdout only)
  merge,    ///< into `out`, interleaved as a user sees it
  capture,  ///< into `err`
};

struct ToolRun {
  int code = -1;    ///< exit code; -1 if the tool did not exit normally
  std::string out;  ///< standard output (and error, with Stderr::merge)
  std::string err;  ///< standard error, with Stderr::capture
};

/// `pawprint ARGS` (ARGS as on a shell command line).
inline ToolRun run_tool(const std::string& args, Stderr stderr_mode = Stderr::discard) {
  ToolRun r;
  std::string err_file;
  std::string command = tool_path().string() + " " + args;
  switch (stderr_mode) {
    case Stderr::discard:
      command += " 2>/dev/null";
      break;
    case Stderr::merge:
      command += " 2>&1";
      break;
    case Stderr::capture: {
      char name[] = "/tmp/pawprint_tool_stderr_XXXXXX";
      const int fd = mkstemp(name);
      if (fd < 0) return r;
      close(fd);
      err_file = name;
      command += " 2>" + err_file;
      break;
    }
  }
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) r.out += buffer.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (!err_file.empty()) {
    std::ifstream in(err_file);
    r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::remove(err_file.c_str());
  }
  return r;
}

}  // namespace pawprint::test
