// SPDX-License-Identifier: Apache-2.0
// A config file for the simulator tests of tests/skills: written once here, used by the
// posture-transition and reach-episode tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "build_paths.hpp"

namespace pawprint::test {

/// Writes `name` in the build folder: the ERS-7 description, a 32 ms scheduler, the mujoco_sim
/// backend on the grey floor with the red mark, then `rest` (the pipeline and behaviour
/// sections, YAML at the top level).
inline std::filesystem::path write_sim_config(const std::string& name, const std::string& rest) {
  const std::string src = PAWPRINT_SOURCE_DIR;
  const std::filesystem::path file = build_dir() / name;
  std::ofstream(file) << "schema_version: 1\n"
                         "robot: { description: "
                      << src
                      << "/configs/robots/ers7.yaml }\n"
                         "scheduler: { period_ms: 32 }\n"
                         "backend:\n  plugin: mujoco_sim\n  params: { world: "
                      << src << "/configs/worlds/grey_floor_red_mark.yaml }\n"
                      << rest;
  return file;
}

}  // namespace pawprint::test
