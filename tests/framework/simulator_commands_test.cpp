// SPDX-License-Identifier: Apache-2.0
// The simulator's commands exist in every build of the tool; built without the simulator
// (PAWPRINT_WITH_MUJOCO=OFF) they exit 2 and say why.
#include <gtest/gtest.h>

#include <string>

#include "tool_run.hpp"

namespace pawprint {
namespace {

const char* const kSimulatorCommands[] = {"sim",       "run",       "eval",
                                          "build-lut", "calibrate", "map-accuracy"};

TEST(SimulatorCommands, ArePresentInEveryBuild) {
  for (const char* command : kSimulatorCommands) {
    const test::ToolRun help = test::run_tool(std::string(command) + " --help");
    EXPECT_EQ(help.code, 0) << command << ": " << help.out;
  }
}

#if !PAWPRINT_WITH_MUJOCO
TEST(SimulatorCommands, ExitTwoAndSayWhyWithoutTheSimulator) {
  for (const char* command : kSimulatorCommands) {
    const test::ToolRun r = test::run_tool(
        std::string(command) + " " + PAWPRINT_SOURCE_DIR + "/configs/reach_mark.yaml --seed 5",
        test::Stderr::capture);
    EXPECT_EQ(r.code, 2) << command;
    EXPECT_NE(r.err.find("pawprint was built without the simulator (PAWPRINT_WITH_MUJOCO=OFF)"),
              std::string::npos)
        << command << ": " << r.err;
  }
  const test::ToolRun help = test::run_tool("--help");
  EXPECT_NE(help.out.find("needs the simulator"), std::string::npos) << help.out;
}
#endif

}  // namespace
}  // namespace pawprint
