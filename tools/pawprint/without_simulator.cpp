// SPDX-License-Identifier: Apache-2.0
// Built instead of commands/sim/*.cpp when pawprint is configured with PAWPRINT_WITH_MUJOCO=OFF:
// the simulator's commands stay listed in `pawprint --help`, and running one exits with code 2
// and says why.
#include "command.hpp"

namespace pawprint::cli {
namespace {

void add_unavailable(CLI::App& app, const std::string& name, const std::string& description) {
  CLI::App* cmd = app.add_subcommand(name, description + " [needs the simulator: not built]");
  cmd->prefix_command();  // accept (and ignore) whatever arguments follow
  cmd->callback([name] {
    throw CommandExit{2, "pawprint " + name +
                             ": pawprint was built without the simulator "
                             "(PAWPRINT_WITH_MUJOCO=OFF); reconfigure with "
                             "-DPAWPRINT_WITH_MUJOCO=ON"};
  });
}

void setup(CLI::App& app) {
  add_unavailable(app, "build-lut",
                  "Build a lookup table for the lookup_table mapper in the simulator");
  add_unavailable(app, "calibrate",
                  "Estimate the camera intrinsics (simulator survey or measured pairs)");
  add_unavailable(app, "eval",
                  "Run many simulated episodes (random marks, varied worlds) per config; report");
  add_unavailable(app, "map-accuracy",
                  "Measure the config's mapper (and detector) against simulator ground truth");
  add_unavailable(app, "run",
                  "Run a behaviour on the simulator to the end; print the result, write pictures");
  add_unavailable(app, "sim", "MuJoCo simulator tools");
}

}  // namespace
}  // namespace pawprint::cli

PAWPRINT_CLI_COMMAND(without_simulator, pawprint::cli::setup);
