// SPDX-License-Identifier: Apache-2.0
// The mapping subcommands of the `pawprint` tool that need the simulator, run as a user would:
// `locate` finds a rendered mark where the supervisor put it, `build-lut` writes a table the
// lookup_table mapper reads.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mapping_test_support.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/lookup_table/table.hpp"
#include "pawprint/sim/floor_survey.hpp"
#include "pawprint/vision/image_io.hpp"
#include "tool_run.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;
using test::run_tool;
using test::ToolRun;

const std::string kSource = PAWPRINT_SOURCE_DIR;

TEST(MappingCli, LocateMapsTheRenderedMarkToWhereTheSupervisorPutIt) {
  Diagnostics d;
  auto world = sim::load_world(kSource + "/configs/worlds/grey_floor_red_mark.yaml", d);
  ASSERT_TRUE(world) << d.to_string();
  JointVector joints = test::robot()->default_posture();
  set_head_angles(joints, HeadAngles{-1.0, 0.0, 0.0});
  sim::FloorSurvey survey(test::robot(), *world, joints);
  const fs::path png =
      fs::temp_directory_path() / ("pawprint_locate_" + std::to_string(::getpid()) + ".png");
  vision::write_image(png, survey.render_target({0.24, 0.03}, 0.3));
  const Eigen::Vector3d truth = survey.target_centre_m();
  for (const char* config : {"map_calibration.yaml", "map_lookup_table.yaml"}) {
    const ToolRun r = run_tool("locate --config " + kSource + "/configs/" + config + " " +
                               png.string() + " --head=-1.0,0,0 --json");
    ASSERT_EQ(r.code, 0) << config << r.out;
    const auto marks = nlohmann::json::parse(r.out)["marks"];
    ASSERT_EQ(marks.size(), 1u) << r.out;
    const Eigen::Vector3d p(marks[0]["point_m"][0].get<double>(),
                            marks[0]["point_m"][1].get<double>(),
                            marks[0]["point_m"][2].get<double>());
    EXPECT_LT((p - truth).norm(), 0.004)
        << config << " " << p.transpose() << " vs " << truth.transpose();
  }
  fs::remove(png);
}

TEST(MappingCli, BuildLutWritesATableOfThePose) {
  const fs::path out =
      fs::temp_directory_path() / ("pawprint_cli_" + std::to_string(::getpid()) + ".lut");
  const ToolRun r =
      run_tool("build-lut --world " + kSource +
               "/configs/worlds/grey_floor_red_mark.yaml --head=-0.9,0.1,0 --step-px 12 "
               "--out " +
               out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const lookup_table::LookupTable t = lookup_table::LookupTable::read(out);
  EXPECT_DOUBLE_EQ(t.header().head.tilt_rad, -0.9);
  EXPECT_DOUBLE_EQ(t.header().head.pan_rad, 0.1);
  EXPECT_EQ(t.header().world, "grey_floor_red_mark");
  EXPECT_GT(t.header().samples, 150);
  EXPECT_GT(t.valid_cells(), 208 * 100);
  EXPECT_EQ(run_tool("build-lut --world " + kSource +
                     "/configs/worlds/grey_floor_red_mark.yaml --head=-3,0,0 --out " + out.string())
                .code,
            2);  // tilt outside its limits
  fs::remove(out);
}

}  // namespace
}  // namespace pawprint
