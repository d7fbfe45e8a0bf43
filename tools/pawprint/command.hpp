// SPDX-License-Identifier: Apache-2.0
// Subcommands of the `pawprint` tool. Each lives in its own file under commands/ and registers
// itself with one macro, so adding a command touches no other file:
//
//   void setup_fk(CLI::App& app) { auto* cmd = app.add_subcommand("fk", "..."); ... }
//   PAWPRINT_CLI_COMMAND(fk, setup_fk);
//
// A command's callback reports failure by throwing CommandExit: exit code 2 for bad input or
// config (usage, validation), 1 for a result that is not ok (documented per command).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "pawprint/core/clock.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/pipeline.hpp"

namespace pawprint::cli {

/// Thrown by a command callback to end the program with `code` after printing `message` (if any)
/// to stderr.
struct CommandExit {
  int code = 1;
  std::string message;
};

bool register_command(const char* name, std::function<void(CLI::App&)> setup);

/// Prints `value` as indented JSON followed by a newline to stdout.
void print_json(const nlohmann::json& value);

/// Adds the required option `--head TILT,PAN,NOD` (radians) of the commands that work at one head
/// pose; it fills `head` with the three angles.
CLI::Option* add_head_option(CLI::App& cmd, std::vector<double>& head);

// The openings the commands share. Each ends the command with CommandExit{2, ...} on bad input.

/// The pipeline of `config`; a config error exits 2 with every diagnostic (FILE:LINE:COL: ...)
/// and their count.
std::unique_ptr<Pipeline> load_pipeline_or_exit(const std::string& config, const Clock& clock);
/// The pipeline's robot description; exits 2 naming the config if it has none.
std::shared_ptr<const RobotModel> robot_or_exit(const Pipeline& pipeline,
                                                const std::string& config);
/// Posture `posture` of `robot` (empty: its default) with the head at `head` (TILT, PAN, NOD from
/// add_head_option); exits 2 for an unknown posture or a head angle outside its joint's limits.
JointVector posture_with_head(const RobotModel& robot, const std::string& posture,
                              const std::vector<double>& head);

}  // namespace pawprint::cli

#define PAWPRINT_CLI_COMMAND(name, setup_fn)                   \
  namespace {                                                  \
  [[maybe_unused]] const bool pawprint_cli_registered_##name = \
      ::pawprint::cli::register_command(#name, setup_fn);      \
  }                                                            \
  static_assert(true, "")
