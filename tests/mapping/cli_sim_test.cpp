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
#include "pawprint/sim/simulator.hpp"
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

// A 40 mm mark, a 4 cm red ball and a red-orange 40 mm square in one rendered view: `locate
// --json` lists them with the floor check's verdict (configs/map_calibration.yaml has a `mark:`
// model): the mark kept at its true size and red, the ball rejected with the reason, the square
// rejected for its hue, and the exit status counts only the mark.
TEST(MappingCli, LocateJsonGivesEachDetectionsFloorCheck) {
  sim::World world = sim::default_world();
  world.marks.clear();
  world.distractors.clear();
  sim::Mark mark;
  mark.name = "mark";
  mark.position_m = {0.27, 0.032};
  mark.yaw_rad = 0.4;
  world.marks.push_back(mark);
  sim::Distractor ball;
  ball.name = "ball";
  ball.kind = sim::DistractorKind::ball;
  ball.size_m = 0.04;
  ball.colour = {0.85, 0.1, 0.1};
  ball.position_m = {0.245, -0.03};
  world.distractors.push_back(ball);
  // The mark's size and shape in red-orange (255, 77, 13): hue 60 × 64 / 242 = 15.9°, not red.
  sim::Distractor square;
  square.name = "red_orange_square";
  square.kind = sim::DistractorKind::square_patch;
  square.size_m = 0.04;
  square.colour = {1.0, 77.0 / 255.0, 13.0 / 255.0};
  square.position_m = {0.33, -0.07};
  world.distractors.push_back(square);
  JointVector joints = test::robot()->default_posture();
  set_head_angles(joints, HeadAngles{-1.0, 0.0, 0.0});
  sim::SimOptions options;
  options.camera_rate_hz = 0.0;
  sim::Simulator simulator(test::robot(), world, options);
  simulator.set_state(simulator.standing_pose(joints), joints);
  const fs::path png =
      fs::temp_directory_path() / ("pawprint_locate_ball_" + std::to_string(::getpid()) + ".png");
  vision::write_image(png, simulator.render_head());
  const ToolRun r = run_tool("locate --config " + kSource + "/configs/map_calibration.yaml " +
                             png.string() + " --head=-1.0,0,0 --json");
  fs::remove(png);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto marks = nlohmann::json::parse(r.out)["marks"];
  ASSERT_EQ(marks.size(), 3u) << r.out;
  int kept = 0, rejected = 0, wrong_hue = 0;
  for (const auto& m : marks) {
    const auto& check = m["floor_check"];
    const double y = m["point_m"][1].get<double>();
    const double x = m["point_m"][0].get<double>();
    if (y > 0.0) {  // the mark, on the left
      EXPECT_EQ(check["verdict"], "kept") << m;
      EXPECT_NEAR(check["size_m"].get<double>(), 0.04, 0.002) << m;
      EXPECT_NEAR(check["hue_deg"].get<double>(), 0.0, 1.0) << m;
      EXPECT_GT(check["colored_pixels"].get<int>(), 20) << m;
      ++kept;
    } else if (x > 0.3) {  // the red-orange square, farthest ahead
      EXPECT_EQ(check["verdict"], "rejected") << m;
      EXPECT_NEAR(check["hue_deg"].get<double>(), 60.0 * 64.0 / 242.0, 1.0) << m;
      EXPECT_NE(check["why"].get<std::string>().find("is not red's"), std::string::npos) << m;
      ++wrong_hue;
    } else {
      EXPECT_EQ(check["verdict"], "rejected") << m;
      EXPECT_FALSE(check["plausible"].get<bool>());
      EXPECT_FALSE(check["why"].get<std::string>().empty());
      ++rejected;
    }
  }
  EXPECT_EQ(kept, 1);
  EXPECT_EQ(rejected, 1);
  EXPECT_EQ(wrong_hue, 1);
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
