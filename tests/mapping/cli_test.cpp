// SPDX-License-Identifier: Apache-2.0
// The mapping subcommands of the `pawprint` tool, run as a user would: `map` agrees with the
// mapper it configures. (`locate` of a rendered mark and `build-lut`: cli_sim_test.cpp.)
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mapping_test_support.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "tool_run.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;
using test::run_tool;
using test::ToolRun;

const std::string kSource = PAWPRINT_SOURCE_DIR;

TEST(MappingCli, MapGivesTheCalibrationMappersPointOrTheReason) {
  const ToolRun r = run_tool("map --config " + kSource +
                             "/configs/map_calibration.yaml 120 130 --head=-0.7,0.2,0 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const HeadAngles head{-0.7, 0.2, 0.0};
  JointVector joints = test::robot()->default_posture();
  set_head_angles(joints, head);
  const FloorPoint f = test::make_mapper("calibration")
                           ->to_floor({120.0, 130.0}, view_geometry(*test::robot(), joints, head));
  ASSERT_TRUE(f.ok());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["point_m"][i].get<double>(), f.point_m[i], 1e-9);
  // Looking straight ahead, the top of the image is sky: exit 1 with the status.
  const ToolRun sky = run_tool("map --config " + kSource +
                               "/configs/map_calibration.yaml 100 5 --head=0,0,0 --json");
  EXPECT_EQ(sky.code, 1);
  EXPECT_EQ(nlohmann::json::parse(sky.out)["status"], "above_horizon");
  // The committed table is for head (-1, 0, 0) only.
  const ToolRun other = run_tool("map --config " + kSource +
                                 "/configs/map_lookup_table.yaml 100 100 --head=-0.7,0,0 --json");
  EXPECT_EQ(other.code, 1);
  EXPECT_EQ(nlohmann::json::parse(other.out)["status"], "pose_not_calibrated");
}

}  // namespace
}  // namespace pawprint
