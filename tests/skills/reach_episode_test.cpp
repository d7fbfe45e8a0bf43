// SPDX-License-Identifier: Apache-2.0
// The reach end to end in the simulator, judged by the simulator's ground truth (paw contact
// point and mark centre, world frame), never by what the robot believes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "build_paths.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/sim/episode.hpp"
#include "pawprint/skills/reach_report.hpp"
#include "sim_config.hpp"

namespace pawprint::sim {
namespace {

std::filesystem::path write_config(const std::string& name, const std::string& behavior) {
  return test::write_sim_config(name,
                                "pipeline:\n"
                                "  detection: { plugin: color_mask }\n"
                                "  mapping: { plugin: calibration }\n"
                                "  reach:\n"
                                "    left_front: { plugin: ers7_leg_ik, params: { leg: LF } }\n"
                                "    right_front: { plugin: ers7_leg_ik, params: { leg: RF } }\n" +
                                    behavior);
}

// The stance and search of behaviors/reach_mark.yaml.
const char* kSequence = R"(behavior:
  plugin: test_skill_sequence
  params:
    skills: [go_to_posture, head_sweep, locate_mark, shift_weight, reach_paw]
    params:
      go_to_posture:
        posture: reach_stance
        head_rad: [-0.35, 0.0, -0.2]
        max_speed_rad_s: 2.0
)";

struct Case {
  double x, y;
  Leg leg;
};

class ReachEpisode : public ::testing::TestWithParam<Case> {};

TEST_P(ReachEpisode, PawLandsOnTheMarkWithoutFalling) {
  const Case c = GetParam();
  EpisodeOptions o;
  o.probe = skills::reach_report();
  o.mark_position_m = Eigen::Vector2d(c.x, c.y);
  o.max_time_s = 40.0;
  const EpisodeResult r = run_episode(write_config("skills_sequence.yaml", kSequence), o);
  std::string states;
  for (const auto& s : r.states) states += s.name + "(" + s.outcome + ") ";
  std::printf("[ two marks ] %s: %s; states %s\n", r.outcome.c_str(), r.reason.c_str(),
              states.c_str());
  ASSERT_EQ(r.outcome, "succeeded") << r.reason << "; states " << states;
  ASSERT_TRUE(r.leg);
  EXPECT_EQ(*r.leg, c.leg);
  ASSERT_TRUE(r.paw_to_mark_m);
  EXPECT_TRUE(r.paw_in_contact);
  EXPECT_LE(*r.paw_to_mark_m, 0.010)
      << "mark at " << c.x << ", " << c.y << "; located within " << r.locate_error_m.value_or(-1.0);
  EXPECT_FALSE(r.fell);
  std::printf(
      "[ episode  ] mark (%.3f, %.3f): %s, %.1f mm (located within %.1f mm), %.1f s simulated, "
      "%.1f s wall\n",
      c.x, c.y, std::string(leg_name(*r.leg)).c_str(), *r.paw_to_mark_m * 1e3,
      r.locate_error_m.value_or(-1) * 1e3, r.sim_time_s, r.wall_time_s);
}

INSTANTIATE_TEST_SUITE_P(Marks, ReachEpisode,
                         ::testing::Values(Case{0.135, 0.105, Leg::LF},
                                           Case{0.135, -0.105, Leg::RF}));

TEST(ReachEpisodeUnreachable, FarMarkEndsUnreachableStanding) {
  EpisodeOptions o;
  o.probe = skills::reach_report();
  o.mark_position_m = Eigen::Vector2d(0.40, 0.0);
  o.max_time_s = 40.0;
  const EpisodeResult r = run_episode(write_config("skills_sequence_far.yaml", kSequence), o);
  EXPECT_EQ(r.outcome, "unreachable") << r.reason;
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.leg);
}

// A mark the camera sees whole but no paw reaches: 7.5 cm ahead of the left front paw and 3.7 cm
// inside its line (world (0.174, 0.030); `pawprint reach-zone` puts it in LF's visible but not its
// reachable cells, > 1 cm from the nearest reachable one). locate_mark checks the balance shift and
// the whole path before choosing, so the episode ends `unreachable` before the weight shift,
// standing, with the reason naming both paws.
TEST(ReachEpisodeUnreachable, SeenButUnreachableMarkIsRejectedBeforeTheShift) {
  EpisodeOptions o;
  o.probe = skills::reach_report();
  o.mark_position_m = Eigen::Vector2d(0.174, 0.030);
  o.max_time_s = 40.0;
  const EpisodeResult r = run_episode(write_config("skills_sequence_inside.yaml", kSequence), o);
  EXPECT_EQ(r.outcome, "unreachable") << r.reason;
  EXPECT_NE(r.reason.find("LF"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("RF"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.fell);
  std::vector<std::string> names;
  for (const auto& s : r.states) names.push_back(s.name);
  EXPECT_EQ(std::find(names.begin(), names.end(), "shift_weight"), names.end());
}

}  // namespace
}  // namespace pawprint::sim

namespace pawprint::sim {
namespace {

// The shipped main job (configs/reach_mark.yaml: state_machine running behaviors/reach_mark.yaml),
// one deterministic episode through every state (the reach mission's CI sample of
// docs/background.md §10 is reach_sample_test.cpp).
TEST(ReachMarkConfig, DefaultEpisodePutsThePawOnTheMark) {
  EpisodeOptions o;
  o.probe = skills::reach_report();
  o.max_time_s = 40.0;
  const EpisodeResult r =
      run_episode(std::filesystem::path(PAWPRINT_SOURCE_DIR) / "configs/reach_mark.yaml", o);
  ASSERT_EQ(r.outcome, "succeeded") << r.reason;
  ASSERT_TRUE(r.paw_to_mark_m);
  EXPECT_TRUE(r.paw_in_contact);
  EXPECT_LE(*r.paw_to_mark_m, 0.010);
  EXPECT_FALSE(r.fell);
  std::vector<std::string> names;
  for (const auto& s : r.states) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"initialise", "search", "locate", "shift_weight",
                                             "relocate", "reach"}));
}

}  // namespace
}  // namespace pawprint::sim

namespace pawprint::sim {
namespace {

// A mark the left front paw stands on (reach_stance puts it at world (0.099, 0.067); the mark's
// centre is 13 mm from it): locate_mark must not use the centroid of what is left. It looks from
// other poses; seen only partly hidden, the episode ends `unreachable` with the reason, or `lost`
// (seen by the sweep, never located); if it is located after all, then within 3 mm of the truth.
// Never `succeeded` on a location it could not justify.
TEST(ReachMarkConfig, MarkPartlyUnderThePawIsNeverLocatedByItsCentroid) {
  EpisodeOptions o;
  o.probe = skills::reach_report();
  o.max_time_s = 40.0;
  o.mark_position_m = Eigen::Vector2d(0.1025, 0.0543);
  o.mark_yaw_rad = 1.53;
  const EpisodeResult r =
      run_episode(std::filesystem::path(PAWPRINT_SOURCE_DIR) / "configs/reach_mark.yaml", o);
  std::string states;
  for (const auto& s : r.states) states += s.name + "(" + s.outcome + ") ";
  std::printf("[ hidden   ] outcome %s: %s; located within %.1f mm; states %s\n", r.outcome.c_str(),
              r.reason.c_str(), r.locate_error_m.value_or(-1.0) * 1e3, states.c_str());
  EXPECT_FALSE(r.fell);
  if (r.outcome == "unreachable") {
    EXPECT_NE(r.reason.find("the mark is partly hidden by the robot ("), std::string::npos)
        << r.reason << "; states " << states;
    EXPECT_EQ(r.states.back().name, "locate") << states;
  } else if (r.outcome == "lost") {
    EXPECT_FALSE(r.locate_error_m) << "lost, yet a location was written: " << r.reason;
  } else {
    ASSERT_TRUE(r.locate_error_m) << r.outcome << ": " << r.reason;
    EXPECT_LE(*r.locate_error_m, 0.003) << r.outcome << ": " << r.reason;
  }
}

}  // namespace
}  // namespace pawprint::sim

namespace pawprint::sim {
namespace {

// Two marks and a red ball (issue 19): a mark the right front paw reaches, a second mark straight
// ahead of the chest where neither paw reaches (the elevator limit keeps them 45 mm from the
// centre line; the sweep, starting at the centre, sees it first), and a red-orange ball. The sweep
// keeps candidates and stops only at one a paw can reach: the right paw goes to the reachable mark.
// (Before, the first mark confirmed was located and the episode ended `unreachable`; the ball is
// set aside by the floor check.)
TEST(ReachMarkConfig, OfTwoMarksTheReachableOneIsReached) {
  EpisodeOptions o;
  o.probe = skills::reach_report();
  o.max_time_s = 60.0;
  o.mark_position_m = Eigen::Vector2d(0.135, -0.105);  // the shipped mark's mirror image: RF's
  o.mark_yaw_rad = -0.26;
  std::string first;
  o.world_variant = [&](const Simulator& config) {
    World w = config.world();
    first = w.marks.front().name;
    Mark second = w.marks.front();
    second.name = "second";
    second.position_m = {0.14, 0.0};  // ahead of the chest: no paw reaches it
    w.marks.push_back(second);
    Distractor ball;
    ball.name = "red_orange_ball";
    ball.kind = DistractorKind::ball;
    ball.size_m = 0.04;
    ball.colour = {1.0, 0.3, 0.05};
    ball.position_m = {0.30, -0.02};
    w.distractors.push_back(ball);
    return w;
  };
  const EpisodeResult r =
      run_episode(std::filesystem::path(PAWPRINT_SOURCE_DIR) / "configs/reach_mark.yaml", o);
  std::string states;
  for (const auto& st : r.states) states += st.name + "(" + st.outcome + ") ";
  std::printf("[ two marks ] %s: %s; states %s\n", r.outcome.c_str(), r.reason.c_str(),
              states.c_str());
  ASSERT_EQ(r.outcome, "succeeded") << r.reason << "; states " << states;
  ASSERT_TRUE(r.leg);
  EXPECT_EQ(*r.leg, Leg::RF);
  ASSERT_TRUE(r.paw_to_mark_m);
  EXPECT_LE(*r.paw_to_mark_m, 0.010);
  EXPECT_EQ(r.touched_mark, first);  // the reachable one, not the one ahead of the chest
  EXPECT_FALSE(r.fell);
}

}  // namespace
}  // namespace pawprint::sim
