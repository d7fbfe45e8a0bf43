// SPDX-License-Identifier: Apache-2.0
// The reach_mark skills one at a time, on a perfect robot (measured joints = commanded joints),
// against independent expectations: the description's speed limits, the posture, forward
// kinematics and the balance computation of the kinematics library.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/paw_choice.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/locate_mark/locate_core.hpp"  // plugins/skills/locate_mark
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/posture_transition.hpp"
#include "pawprint/skills/reach_path.hpp"
#include "pawprint/skills/reach_zone.hpp"
#include "pawprint/skills/skill_support.hpp"
#include "reach_stages.hpp"
#include "robot_fixture.hpp"
#include "tucked_stance.hpp"

namespace pawprint {
namespace {

std::shared_ptr<const RobotModel> model() { return test::ers7(); }
using Stages = test::ReachStages;

std::unique_ptr<Skill> make_skill(const std::string& name,
                                  const std::map<std::string, ParamValue>& given = {}) {
  auto skill = Registry::instance().create<Skill>(name);
  ParamSet p = default_params(Registry::instance().find("skill", name)->schema());
  for (const auto& [k, v] : given) p.set(k, v, true);
  PluginContext c;
  c.instance = name;
  c.plugin = name;
  c.robot = model();
  skill->configure(p, c);
  skill->activate();
  return skill;
}

/// A perfect robot: what was commanded is measured next tick. Perception is scripted per tick.
struct Harness {
  explicit Harness(JointVector start) { sensors.joint_rad = start; }
  Stages stages{{{"left_front", "LF"}, {"right_front", "RF"}}};
  Blackboard blackboard;
  SensorSnapshot sensors;
  Perception perception;
  double period = 0.032;
  std::uint64_t tick_count = 0;
  std::vector<JointVector> sent;  ///< commanded joints after every tick

  SkillResult tick(Skill& skill, double time_in_state) {
    JointCommandBuilder command;
    TickContext ctx{tick_count, tick_count * period, period, sensors, perception, command, stages};
    SkillTick t{ctx, blackboard, time_in_state};
    SkillResult r = skill.tick(t);
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (command.command().target_rad[i]) sensors.joint_rad[i] = *command.command().target_rad[i];
    }
    sent.push_back(sensors.joint_rad);
    ++tick_count;
    return r;
  }
  /// Ticks until the skill finishes or `max_ticks`.
  SkillResult run(Skill& skill, int max_ticks, const std::function<void(int)>& before = {}) {
    SkillResult r;
    for (int i = 0; i < max_ticks; ++i) {
      if (before) before(i);
      r = tick(skill, i * period);
      if (r.status != BehaviorStatus::running) return r;
    }
    return r;
  }
  /// The largest joint speed seen, as a fraction of min(cap, the joint's limit).
  double worst_speed_ratio(const JointVector& start, double cap) const {
    double worst = 0.0;
    JointVector prev = start;
    for (const JointVector& q : sent) {
      for (std::size_t i = 0; i < kJointCount; ++i) {
        const double limit = std::min(cap, model()->max_speed_rad_s(static_cast<JointId>(i)));
        if (limit > 0.0) worst = std::max(worst, std::fabs(q[i] - prev[i]) / period / limit);
      }
      prev = q;
    }
    return worst;
  }
};

/// The stance of behaviors/reach_mark.yaml (initialise): knees bent for a longer reach.
JointVector reach_stance() { return model()->posture("reach_crouch"); }

JointVector crouched() {
  JointVector q = model()->default_posture();
  for (Leg l : kAllLegs) q[index_of(leg_joint(l, 2))] = 1.0;
  q[index_of(JointId::head_pan)] = 0.6;
  return q;
}

TEST(GoToPosture, ReachesThePostureWithoutExceedingTheSpeedLimit) {
  const JointVector start = crouched();
  Harness h(start);
  // The joint trajectory (transition: joints); the planted transition is tested below.
  auto skill = make_skill("go_to_posture", {{"max_speed_rad_s", 0.7},
                                            {"head_rad", std::vector<double>{-0.8, 0.2, 0.1}},
                                            {"transition", std::string("joints")}});
  const SkillResult r = h.run(*skill, 500);
  ASSERT_EQ(r.status, BehaviorStatus::succeeded);
  JointVector expected = model()->default_posture();
  expected[index_of(JointId::head_tilt)] = -0.8;
  expected[index_of(JointId::head_pan)] = 0.2;
  expected[index_of(JointId::head_nod)] = 0.1;
  for (JointId j : {JointId::lf_j3, JointId::rh_j3, JointId::head_tilt, JointId::head_pan,
                    JointId::head_nod, JointId::lf_j1}) {
    EXPECT_NEAR(h.sensors.joint_rad[index_of(j)], expected[index_of(j)], 1e-9) << joint_name(j);
  }
  EXPECT_LE(h.worst_speed_ratio(start, 0.7), 1.0 + 1e-9);
  // Smooth: it actually used most of the allowed speed, not a crawl (1.0 rad at 0.7 rad/s).
  EXPECT_GT(h.worst_speed_ratio(start, 0.7), 0.8);
  // The knees had to move 1.0 − 0.5236 rad: at ≤ 0.7 rad/s that takes ≥ 0.68 s.
  EXPECT_GE(h.tick_count * h.period, 0.476 / 0.7);
}

// --- go_to_posture's transitions ---------------------------------------------------------------

/// Each foot's contact in floor coordinates relative to the front paws' mean contact, from the
/// forward kinematics and the stance of `q` (the anchor of posture_transition.hpp: the front
/// paws' mean stays put, heading along the LF–RF line's normal).
std::array<Eigen::Vector2d, 4> feet_from_front_anchor(const JointVector& q) {
  const Stance st = compute_stance(*model(), q);
  const FloorFrame f = floor_frame(st.floor);
  std::array<Eigen::Vector2d, 4> p;
  for (Leg l : kAllLegs) {
    p[static_cast<std::size_t>(l)] =
        f.to_2d(model()->foot_point(l, leg_angles(q, l), FootPoint::ball_centre) -
                model()->ball_radius_m() * st.floor.normal);
  }
  const Eigen::Vector2d lf = p[0], rf = p[1];
  const Eigen::Vector2d across = (lf - rf).normalized();  // left, along the floor
  const Eigen::Vector2d forward(across.y(), -across.x());
  std::array<Eigen::Vector2d, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d d = p[i] - 0.5 * (lf + rf);
    out[i] = Eigen::Vector2d(d.dot(forward), d.dot(across));
  }
  return out;
}

JointVector crouch_goal() {
  JointVector q = model()->posture("reach_crouch");
  set_head_angles(q, HeadAngles{-0.35, 0.0, -0.2});
  return q;
}

/// The millimetres the reason gives for `leg` ("LH 52.3 mm"), or −1 if it does not name it.
double reported_mm(const std::string& reason, Leg leg) {
  const std::string name = std::string(leg_name(leg)) + " ";
  const auto at = reason.find(name);
  if (at == std::string::npos) return -1.0;
  return std::stod(reason.substr(at + name.size()));
}

TEST(GoToPosture, JointsModeReportsTheFeetThatWouldSlideToTheCrouch) {
  // Truth: where each foot stands relative to the front paws at both ends (FK + stance). The path
  // length over the floor is at least the distance between its ends.
  const JointVector start = model()->default_posture();
  const JointVector goal = crouch_goal();
  const auto a = feet_from_front_anchor(start), b = feet_from_front_anchor(goal);
  Harness h(start);
  auto skill = make_skill("go_to_posture", {{"posture", std::string("reach_crouch")},
                                            {"head_rad", std::vector<double>{-0.35, 0.0, -0.2}},
                                            {"transition", std::string("joints")}});
  const SkillResult r = h.run(*skill, 1000);
  ASSERT_EQ(r.status, BehaviorStatus::succeeded);
  for (Leg l : kAllLegs) {
    const auto i = static_cast<std::size_t>(l);
    const double moved = (b[i] - a[i]).norm();
    const double mm = reported_mm(r.reason, l);
    if (moved > 0.003) {
      ASSERT_GT(mm, 0.0) << leg_name(l) << " moves " << moved * 1e3 << " mm: " << r.reason;
      EXPECT_GE(mm, moved * 1e3 - 0.05) << leg_name(l);
      EXPECT_LE(mm, moved * 1e3 * 1.5) << leg_name(l);
    } else {
      EXPECT_LT(mm, 0.0) << leg_name(l) << " moves " << moved * 1e3 << " mm: " << r.reason;
    }
  }
  // The crouch moves the hind paws 13 mm closer to the front paws: the hind feet are named.
  EXPECT_GT((b[2] - a[2]).norm(), 0.01);
  EXPECT_GT(reported_mm(r.reason, Leg::LH), 10.0) << r.reason;
  EXPECT_GT(reported_mm(r.reason, Leg::RH), 10.0) << r.reason;
  EXPECT_LT(reported_mm(r.reason, Leg::LF), 0.0) << r.reason;
  // Joints mode is a plain joint interpolation: it ends on the goal.
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (head_and_leg_joints()[j]) {
      EXPECT_NEAR(h.sensors.joint_rad[j], goal[j], 1e-9);
    }
  }
}

TEST(GoToPosture, NoFootNamedWhenTheLegsDoNotMove) {
  Harness h(model()->default_posture());
  auto skill = make_skill("go_to_posture", {{"head_rad", std::vector<double>{-0.8, 0.2, 0.1}}});
  const SkillResult r = h.run(*skill, 500);
  ASSERT_EQ(r.status, BehaviorStatus::succeeded);
  EXPECT_NE(r.reason.find("no foot would slide"), std::string::npos) << r.reason;
}

/// Runs go_to_posture planted from the default stand to `goal` on the perfect robot and checks,
/// from the forward kinematics of every commanded tick: at least three feet on the floor, the
/// centre of mass inside the others when one is up, no foot on the floor ever moving relative to
/// the front paws (which must keep their distance), each foot that moves doing so only while it
/// is off the floor (one step each), and the end on the goal.
void expect_planted_transition(const JointVector& goal,
                               const std::map<std::string, ParamValue>& params,
                               const std::vector<Leg>& expected_steppers, int steps_each = 1) {
  const JointVector start = model()->default_posture();
  Harness h(start);
  auto skill = make_skill("go_to_posture", params);
  const SkillResult r = h.run(*skill, 4000);
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  EXPECT_EQ(r.reason.find("impossible"), std::string::npos) << r.reason;
  for (Leg l : expected_steppers) {
    EXPECT_NE(r.reason.find(std::string(leg_name(l)) + " "), std::string::npos) << r.reason;
  }
  EXPECT_NE(r.reason.find("steps "), std::string::npos) << r.reason;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (head_and_leg_joints()[j]) {
      EXPECT_NEAR(h.sensors.joint_rad[j], goal[j], 1e-9) << j;
    }
  }
  EXPECT_LE(h.worst_speed_ratio(start, 1.0), 1.0 + 1e-9);

  std::array<Eigen::Vector2d, 4> last = feet_from_front_anchor(start);
  std::array<int, 4> lifts{};
  std::array<bool, 4> was_up{};
  std::array<double, 4> drift{};
  const auto dist = [](const std::array<Eigen::Vector2d, 4>& p) { return (p[0] - p[1]).norm(); };
  const double front_gap = dist(last);
  double worst_front_gap = 0.0, worst_margin = 1.0;
  for (const JointVector& q : h.sent) {
    const Stance st = compute_stance(*model(), q);
    const auto now = feet_from_front_anchor(q);
    worst_front_gap = std::max(worst_front_gap, std::fabs(dist(now) - front_gap));
    int up = 0;
    for (Leg l : kAllLegs) {
      const auto i = static_cast<std::size_t>(l);
      const bool is_up = st.clearance_m[i] > skills::kOnFloorClearanceM;
      if (is_up) {
        ++up;
        if (!was_up[i]) ++lifts[i];
        worst_margin = std::min(worst_margin, compute_balance(*model(), q, l).margin_m);
      } else {
        // A foot that just landed starts anew where it landed.
        if (!was_up[i]) drift[i] = std::max(drift[i], (now[i] - last[i]).norm());
        last[i] = now[i];
      }
      was_up[i] = is_up;
    }
    EXPECT_LE(up, 1);
  }
  EXPECT_LT(worst_front_gap, 1e-4) << "the front paws' distance changed";
  const auto end = feet_from_front_anchor(goal);
  for (Leg l : kAllLegs) {
    const auto i = static_cast<std::size_t>(l);
    const bool steps =
        std::find(expected_steppers.begin(), expected_steppers.end(), l) != expected_steppers.end();
    EXPECT_EQ(lifts[i], steps ? steps_each : 0) << leg_name(l);
    // Between ticks on the floor a foot moves at most what the last body move absorbs (< 3 mm
    // in total, spread over the move), never by a slide of its own.
    EXPECT_LT(drift[i], 0.0005) << leg_name(l);
    EXPECT_LT((last[i] - end[i]).norm(), 1e-6) << leg_name(l);
  }
  if (!expected_steppers.empty()) {
    EXPECT_GT(worst_margin, 0.010);
  }
  std::printf("[ planted  ] %s; %.2f s\n", r.reason.c_str(), h.tick_count * h.period);
}

TEST(GoToPosture, PlantedStepsTheHindFeetIntoTheCrouch) {
  expect_planted_transition(crouch_goal(),
                            {{"posture", std::string("reach_crouch")},
                             {"head_rad", std::vector<double>{-0.35, 0.0, -0.2}}},
                            {Leg::LH, Leg::RH});
}

TEST(GoToPosture, PlantedStepsTheHindFeetIntoATuckedStance) {
  const test::TuckedStance tucked = test::tucked_stance(*model());
  JointVector goal = model()->default_posture();
  for (Leg l : kAllLegs) set_leg_angles(goal, l, is_front(l) ? tucked.front : tucked.hind);
  const std::vector<double> front(tucked.front.data(), tucked.front.data() + 3);
  const std::vector<double> hind(tucked.hind.data(), tucked.hind.data() + 3);
  expect_planted_transition(goal, {{"front_leg_rad", front}, {"hind_leg_rad", hind}},
                            {Leg::LH, Leg::RH});
}

// The hind paws must move 94 mm forward relative to the front paws: too far for one step, so the
// plan splits the move into stages (the smallest k that checks), each hind paw stepping k times;
// every commanded tick checked by the forward kinematics as above (planted feet on the floor and
// still, at most one foot up, COM margin > 10 mm while one is).
TEST(GoToPosture, PlantedStepsTheHindFeetIntoTheReachStanceInSeveralSteps) {
  const JointVector goal = model()->posture("reach_stance");
  const skills::PostureTransition t =
      skills::plan_posture_transition(*model(), model()->default_posture(), goal);
  ASSERT_TRUE(t.ok()) << t.failure;
  EXPECT_GE(t.stages, 2);
  EXPECT_LE(t.stages, 6);
  std::printf("[ planted  ] reach_stance: %s, k = %d, last steps at %.0f %% of the way\n",
              t.summary().c_str(), t.stages, 100.0 * t.step_pose_fraction);
  for (const auto& p : t.phases) std::printf("[ planted  ]   %s\n", p.label.c_str());
  expect_planted_transition(goal, {{"posture", std::string("reach_stance")}}, {Leg::LH, Leg::RH},
                            t.stages);
}

TEST(PostureTransition, AnUnevenTargetIsAClearError) {
  JointVector goal = model()->default_posture();
  set_leg_angles(goal, Leg::LF, LegAngles(0.0, 0.0, 1.5));  // a raised paw
  const skills::PostureTransition t =
      skills::plan_posture_transition(*model(), model()->default_posture(), goal);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.failure.find("not on one plane"), std::string::npos) << t.failure;
}

TEST(HeadSweep, NotFoundAfterAFullSweepWithinThePanRange) {
  Harness h(model()->default_posture());
  auto skill = make_skill("head_sweep", {{"pan_max_rad", 0.8}});
  CameraFrame frame;
  double min_pan = 0, max_pan = 0, min_tilt = 0;
  const SkillResult r = h.run(*skill, 2000, [&](int) {
    h.perception.frame = &frame;  // a frame every tick, never a mark
    min_pan = std::min(min_pan, h.sensors.joint_rad[index_of(JointId::head_pan)]);
    max_pan = std::max(max_pan, h.sensors.joint_rad[index_of(JointId::head_pan)]);
    min_tilt = std::min(min_tilt, h.sensors.joint_rad[index_of(JointId::head_tilt)]);
  });
  EXPECT_EQ(r.outcome, "not_found");
  EXPECT_NEAR(max_pan, 0.8, 1e-6);
  EXPECT_NEAR(min_pan, -0.8, 1e-6);
  EXPECT_NEAR(min_tilt, -1.3, 1e-6);  // the last default tilt level
  EXPECT_LE(h.worst_speed_ratio(model()->default_posture(), 0.8), 1.0 + 1e-9);
}

Eigen::Vector3d near_paw(Leg leg, double dx, double dy);

// A detection the floor check put at `floor_m` (its outline's floor centroid, body frame).
Detection seen_at(const Eigen::Vector3d& floor_m, const Eigen::Vector2d& pixel = {50, 60}) {
  Detection d;
  d.centre_px = pixel;
  d.floor.checked = d.floor.whole = d.floor.from_outline = true;
  d.floor.centre_m = floor_m;
  return d;
}

// A candidate a front paw reaches ends the sweep on the frame that confirms it.
TEST(HeadSweep, SucceedsOnTheNthConsecutiveFrameWithAReachableMark) {
  Harness h(reach_stance());
  auto skill = make_skill("head_sweep", {{"confirm_frames", std::int64_t{3}}});
  CameraFrame frame;
  const Eigen::Vector3d mark = near_paw(Leg::RF, 0.01, -0.005);
  const Detection d = seen_at(mark);
  // Frames on every other tick; marks in frames 2, 4, 5, 6 → done on frame 6 (tick 11).
  int frames = 0, done_tick = -1;
  for (int i = 0; i < 40 && done_tick < 0; ++i) {
    h.perception = Perception{};
    if (i % 2 == 1) {
      ++frames;
      h.perception.frame = &frame;
      if (frames == 2 || frames >= 4) h.perception.detections = {d};
    }
    if (h.tick(*skill, i * h.period).status == BehaviorStatus::succeeded) done_tick = i;
  }
  EXPECT_EQ(done_tick, 11);
  EXPECT_EQ(h.blackboard.get(skills::key::kPixel), Eigen::Vector2d(50, 60));
  EXPECT_LT((h.blackboard.get(skills::key::kSearchAim) - mark).norm(), 1e-12);
  EXPECT_TRUE(h.blackboard.get(skills::key::kSearchAimReachable));
}

// head_sweep at one tilt (-0.8 rad), fast (5 rad/s), confirm_frames 3, driven on `h` with a
// frame every tick (its head: the measured head angles) whose detections `seen(frame, index)`
// gives.
SkillResult quick_sweep(
    Harness& h, const std::function<std::vector<Detection>(const CameraFrame&, int)>& seen) {
  auto skill = make_skill("head_sweep", {{"confirm_frames", std::int64_t{3}},
                                         {"tilt_levels_rad", std::vector<double>{-0.8}},
                                         {"max_speed_rad_s", 5.0}});
  CameraFrame frame;
  int frames = 0;
  return h.run(*skill, 2000, [&](int) {
    h.perception = Perception{};
    frame.head = head_angles(h.sensors.joint_rad);
    h.perception.frame = &frame;
    h.perception.detections = seen(frame, frames++);
  });
}

// Candidates, not the first hit (issue 19): an unreachable mark confirmed first does not end the
// sweep; at its end the reachable candidate is chosen. Without one, the nearest confirmed one is
// (locate_mark then says why it is out of reach); a thing seen in one frame only is not confirmed.
TEST(HeadSweep, KeepsCandidatesAndChoosesTheReachableOne) {
  const Eigen::Vector3d reachable = near_paw(Leg::RF, 0.01, -0.005);
  const Eigen::Vector3d far = near_paw(Leg::LF, 0.25, 0.05);
  const Eigen::Vector3d farther = near_paw(Leg::LF, 0.35, 0.05);
  const auto sweep = [&](const std::function<std::vector<Detection>(int frame)>& seen) {
    Harness h(reach_stance());
    const SkillResult r = quick_sweep(h, [&](const CameraFrame&, int f) { return seen(f); });
    return std::pair(r, h.blackboard.find(skills::key::kSearchAim)
                            ? std::optional(h.blackboard.get(skills::key::kSearchAim))
                            : std::nullopt);
  };
  // The far mark in frames 0-9, the reachable one in frames 20-22 (the sweep goes on after the
  // far one is confirmed, and stops when the reachable one is).
  auto [r, aim] = sweep([&](int f) {
    std::vector<Detection> d;
    if (f < 10) d.push_back(seen_at(far));
    if (f >= 20 && f < 23) d.push_back(seen_at(reachable));
    return d;
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  ASSERT_TRUE(aim);
  EXPECT_LT((*aim - reachable).norm(), 1e-12);
  EXPECT_NE(r.reason.find("reachable by RF (2 candidate(s), 2 confirmed)"), std::string::npos)
      << r.reason;
  // Two far marks and a reachable one seen in two frames only: the nearer far one, at the end.
  std::tie(r, aim) = sweep([&](int f) {
    std::vector<Detection> d;
    if (f < 5) d.push_back(seen_at(farther));
    if (f >= 10 && f < 15) d.push_back(seen_at(far));
    if (f == 20 || f == 22) d.push_back(seen_at(reachable));
    return d;
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  ASSERT_TRUE(aim);
  EXPECT_LT((*aim - far).norm(), 1e-12);
  EXPECT_NE(r.reason.find("the nearest confirmed at the end of the sweep, none reachable ("),
            std::string::npos)
      << r.reason;
  // Nothing confirmed: not_found, with the count.
  std::tie(r, aim) = sweep([&](int f) {
    return f == 3 ? std::vector<Detection>{seen_at(far)} : std::vector<Detection>{};
  });
  EXPECT_EQ(r.outcome, "not_found");
  EXPECT_NE(r.reason.find("1 candidate(s) seen, none in 3 consecutive frames"), std::string::npos)
      << r.reason;
  EXPECT_FALSE(aim);
}

// A candidate near one locate_mark lost before (search.ruled_out_m: e.g. a red patch larger than
// the mark, glimpsed in part) is passed over, even where a paw reaches it: the sweep goes on and
// chooses the other one (before, the search chose the lost one again until the time limit).
TEST(HeadSweep, PassesOverACandidateLocateMarkLostBefore) {
  const Eigen::Vector3d reachable = near_paw(Leg::RF, 0.01, -0.005);
  const Eigen::Vector3d far = near_paw(Leg::LF, 0.25, 0.05);
  Harness h(reach_stance());
  h.blackboard.set(skills::key::kRuledOut,
                   std::vector<Eigen::Vector3d>{reachable + Eigen::Vector3d(0.02, 0.01, 0.0)});
  const SkillResult r = quick_sweep(h, [&](const CameraFrame&, int f) {
    std::vector<Detection> d;
    if (f < 6) d.push_back(seen_at(reachable));
    if (f >= 10 && f < 16) d.push_back(seen_at(far));
    return d;
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  EXPECT_LT((h.blackboard.get(skills::key::kSearchAim) - far).norm(), 1e-12);
  EXPECT_FALSE(h.blackboard.get(skills::key::kSearchAimReachable));
  EXPECT_NE(r.reason.find("none reachable"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("2 candidate(s), 1 confirmed, 1 passed over (lost before)"),
            std::string::npos)
      << r.reason;
}

// Chosen at the end of the sweep, a candidate is handed to locate_mark with the head back where
// it last saw it whole (in the eval, locate_mark's look_at from the sweep's end saw nothing near
// a near-miss mark by the paw: the leg hid it from there).
TEST(HeadSweep, TurnsBackToWhereItLastSawTheCandidateItChoosesAtTheEnd) {
  const Eigen::Vector3d far = near_paw(Leg::LF, 0.25, 0.05);
  Harness h(reach_stance());
  HeadAngles last_whole;
  const SkillResult r = quick_sweep(h, [&](const CameraFrame& frame, int f) {
    Detection d = seen_at(far);
    if (f >= 20 && f < 24) last_whole = frame.head;
    if (f >= 24) d.floor.whole = false;  // then seen only in part
    return f >= 20 && f < 26 ? std::vector<Detection>{d} : std::vector<Detection>{};
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  const HeadAngles end = head_angles(h.blackboard.get(skills::key::kCommanded));
  EXPECT_NEAR(end.tilt_rad, last_whole.tilt_rad, 1e-9);
  EXPECT_NEAR(end.pan_rad, last_whole.pan_rad, 1e-9);
  EXPECT_NEAR(end.nod_rad, last_whole.nod_rad, 1e-9);
  std::printf("[ returns  ] to pan %.3f rad (the sweep ended at -0.9)\n", last_whole.pan_rad);
  EXPECT_GT(std::fabs(last_whole.pan_rad), 0.1);           // not the sweep's first pose
  EXPECT_GT(std::fabs(last_whole.pan_rad - (-0.9)), 0.1);  // nor its last
}

// A floor point `dx` ahead of and `dy` beside a front paw's contact point in the reach stance.
Eigen::Vector3d near_paw(Leg leg, double dx, double dy) {
  const JointVector q = reach_stance();
  const Stance s = compute_stance(*model(), q);
  Eigen::Vector3d p = s.contact_m[static_cast<std::size_t>(leg)];
  return p + dx * Eigen::Vector3d::UnitX() + dy * Eigen::Vector3d::UnitY();
}

// The search's candidate not seen near its point from there (nothing the floor check keeps within
// aim_radius_m). Judged reachable by the search: lost, and the candidate goes on
// search.ruled_out_m (added to what is there) so that the next search passes over it. Judged out
// of reach (the nearest of a sweep that saw nothing reachable): unreachable, nothing ruled out
// (before, the search swept again and again until the episode's time limit).
TEST(LocateMark, ACandidateItLosesIsPassedOverByTheNextSearchIfItWasJudgedReachable) {
  for (const bool reachable : {true, false}) {
    SCOPED_TRACE(reachable ? "judged reachable" : "judged out of reach");
    Harness h(reach_stance());
    const Eigen::Vector3d aim = near_paw(Leg::LF, 0.2, 0.05);
    const Eigen::Vector3d before(0.3, -0.1, 0.0);
    h.blackboard.set(skills::key::kSearchAim, aim);
    h.blackboard.set(skills::key::kSearchAimReachable, reachable);
    h.blackboard.set(skills::key::kRuledOut, std::vector<Eigen::Vector3d>{before});
    auto skill = make_skill("locate_mark", {{"max_missed_frames", std::int64_t{5}}});
    CameraFrame frame;
    const SkillResult r = h.run(*skill, 2000, [&](int) {
      h.perception = Perception{};
      frame.head = head_angles(h.sensors.joint_rad);
      h.perception.frame = &frame;
      // Something plausible 0.1 m off the candidate: not it.
      h.perception.detections = {seen_at(aim + Eigen::Vector3d(0.0, 0.1, 0.0))};
    });
    const auto& ruled_out = h.blackboard.get(skills::key::kRuledOut);
    if (reachable) {
      EXPECT_EQ(r.outcome, "lost") << r.reason;
      EXPECT_NE(r.reason.find("the next search passes over it"), std::string::npos) << r.reason;
      ASSERT_EQ(ruled_out.size(), 2u);
      EXPECT_EQ(ruled_out[0], before);
      EXPECT_LT((ruled_out[1] - aim).norm(), 1e-12);
    } else {
      EXPECT_EQ(r.outcome, "unreachable") << r.reason;
      EXPECT_NE(r.reason.find("judged out of reach"), std::string::npos) << r.reason;
      ASSERT_EQ(ruled_out.size(), 1u);
      EXPECT_EQ(ruled_out[0], before);
    }
  }
}

// The search's candidate that locate never judges the whole mark from any pose it may use, and
// that the robot never hides (in the eval: a red box glimpsed at the image edge in the sweep,
// taken for a reachable candidate): lost and ruled out, so the next search passes over it and can
// find the mark (it was `unreachable`, which ended the episode). Hidden by the robot instead, it
// stays `unreachable`: that one is there, the leg is in the way. So does a choice the search
// judged out of reach (the eval's far marks timed out when a full sweep was repeated for it).
TEST(LocateMark, AReachableCandidateNeverJudgedWholeIsLostAndRuledOutUnlessTheRobotHidIt) {
  const Eigen::Vector3d aim = near_paw(Leg::LF, 0.04, 0.03);
  for (const auto& [by_robot, reachable] :
       {std::pair{false, true}, std::pair{true, true}, std::pair{false, false}}) {
    Harness h(reach_stance());
    h.blackboard.set(skills::key::kSearchAim, aim);
    h.blackboard.set(skills::key::kSearchAimReachable, reachable);
    auto skill = make_skill("locate_mark", {{"max_view_changes", std::int64_t{2}}});
    CameraFrame frame;
    const SkillResult r = h.run(*skill, 3000, [&](int) {
      h.perception = Perception{};
      frame.head = head_angles(h.sensors.joint_rad);
      h.perception.frame = &frame;
      Detection d = seen_at(aim);
      d.floor.whole = false;
      d.floor.why = "longest floor side 61 mm";
      if (by_robot) {
        d.partly_hidden = true;
        d.hidden_by = "robot: left front leg";
      }
      h.perception.detections = {d};
      FloorPoint p;
      p.point_m = aim;
      h.perception.target = p;
    });
    const auto* ruled_out = h.blackboard.find(skills::key::kRuledOut);
    if (by_robot) {
      EXPECT_EQ(r.outcome, "unreachable") << r.reason;
      EXPECT_NE(r.reason.find("partly hidden by the robot"), std::string::npos) << r.reason;
      EXPECT_EQ(ruled_out, nullptr);
    } else if (!reachable) {
      // The nearest of a full sweep that saw nothing reachable: searching again costs a sweep.
      EXPECT_EQ(r.outcome, "unreachable") << r.reason;
      EXPECT_NE(r.reason.find("not judged the whole mark"), std::string::npos) << r.reason;
      EXPECT_EQ(ruled_out, nullptr);
    } else {
      EXPECT_EQ(r.outcome, "lost") << r.reason;
      EXPECT_NE(r.reason.find("not judged the whole mark (longest floor side 61 mm)"),
                std::string::npos)
          << r.reason;
      EXPECT_NE(r.reason.find("the next search passes over it"), std::string::npos) << r.reason;
      ASSERT_NE(ruled_out, nullptr);
      ASSERT_EQ(ruled_out->size(), 1u);
      EXPECT_LT(((*ruled_out)[0] - aim).norm(), 1e-12);
    }
  }
}

TEST(LocateMark, ChoosesTheNearerPawWithTheRealIk) {
  Stages stages({{"left_front", "LF"}, {"right_front", "RF"}});
  const JointVector q = reach_stance();
  const auto left = skills::decide_paw(*model(), stages, q, near_paw(Leg::LF, 0.01, 0.0), 0.015);
  ASSERT_TRUE(left.leg) << left.reason;
  EXPECT_EQ(*left.leg, Leg::LF);
  EXPECT_EQ(left.solver, "left_front");
  const auto right = skills::decide_paw(*model(), stages, q, near_paw(Leg::RF, 0.01, 0.0), 0.015);
  ASSERT_TRUE(right.leg) << right.reason;
  EXPECT_EQ(*right.leg, Leg::RF);
  EXPECT_EQ(right.solver, "right_front");
}

TEST(LocateMark, UnreachableForAFarMarkAndWithoutAReachInstance) {
  Stages stages({{"left_front", "LF"}, {"right_front", "RF"}});
  const JointVector q = reach_stance();
  const auto far = skills::decide_paw(*model(), stages, q, near_paw(Leg::LF, 0.30, 0.0), 0.015);
  EXPECT_FALSE(far.leg);
  EXPECT_NE(far.reason.find("cannot reach"), std::string::npos) << far.reason;
  Stages only_right(std::vector<std::pair<std::string, std::string>>{{"right_front", "RF"}});
  const auto no_lf =
      skills::decide_paw(*model(), only_right, q, near_paw(Leg::LF, 0.01, 0.0), 0.015);
  EXPECT_FALSE(no_lf.leg);
  EXPECT_NE(no_lf.reason.find("no reach instance for LF"), std::string::npos) << no_lf.reason;
}

TEST(LocateMark, LookAtPutsTheTargetOnTheOpticalAxis) {
  const PinholeIntrinsics& k = model()->camera().intrinsics();
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.2, 0.05, -0.12), Eigen::Vector3d(0.22, -0.08, -0.11),
        Eigen::Vector3d(0.3, 0.15, -0.12)}) {
    const HeadAngles h = locate_mark::look_at(*model(), target, HeadAngles{-0.5, 0.0, -0.2}, -0.2);
    const CameraPose c = model()->camera_pose(h);
    const auto px = project(k, c.axes.transpose() * (target - c.position_m));
    ASSERT_TRUE(px) << target.transpose();
    EXPECT_NEAR(px->x(), k.cx_px, 0.5) << target.transpose();
    EXPECT_NEAR(px->y(), k.cy_px, 0.5) << target.transpose();
    EXPECT_DOUBLE_EQ(h.nod_rad, -0.2);
  }
}

TEST(LocateMark, AveragesTheMappedFramesAndWritesTheBlackboard) {
  Harness h(reach_stance());
  auto skill =
      make_skill("locate_mark", {{"frames", std::int64_t{4}}, {"centre_tolerance_px", 0.0}});
  CameraFrame frame;
  const Eigen::Vector3d truth = near_paw(Leg::RF, 0.01, -0.005);
  const double noise[4] = {0.004, -0.002, -0.004, 0.002};  // mean 0
  const SkillResult r = h.run(*skill, 10, [&](int i) {
    h.perception = Perception{};
    h.perception.frame = &frame;
    FloorPoint p;
    p.point_m = truth + Eigen::Vector3d(noise[i % 4], -noise[i % 4], 0.0);
    h.perception.target = p;
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  EXPECT_EQ(h.tick_count, 4u);
  EXPECT_LT((h.blackboard.get(skills::key::kTarget) - truth).norm(), 1e-12);
  // The frames' spread: each is (n, -n) off the mean, n = 4, 2, 4, 2 mm: RMS sqrt(2 * 10) mm.
  EXPECT_NEAR(h.blackboard.get(skills::key::kTargetSpread), std::sqrt(20.0) * 1e-3, 1e-12);
  EXPECT_EQ(h.blackboard.get(skills::key::kLeg), Leg::RF);
  EXPECT_EQ(h.blackboard.get(skills::key::kSolver), "right_front");
}

// Only detections the floor check judged the whole mark are averaged (the config's mark: model;
// the scheduler sets the verdict, runtime/floor_check.hpp): the centre of a part of the mark (a
// colour mask that accepted only some of it, as on a dim wood floor in the eval: located 24 mm
// off, and the paw sent there claimed success) is not its centre. A region the check could not
// judge (its outline not all on the mapped floor) is looked at from another pose; without a
// check (no mark: section) every plausible detection is averaged.
TEST(LocateMark, AveragesOnlyDetectionsTheFloorCheckJudgedWhole) {
  JointVector q = reach_stance();
  const Eigen::Vector3d centre = near_paw(Leg::RF, 0.01, -0.005);
  set_head_angles(q, locate_mark::look_at(*model(), centre, head_angles(q), -0.2));  // aimed at it
  const std::map<std::string, ParamValue> params = {{"frames", std::int64_t{3}},
                                                    {"centre_tolerance_px", 0.0},
                                                    {"max_view_changes", std::int64_t{0}}};
  // Locates a mark whose detection carries `floor` (sizes 39.0, 40.5, 41.0 mm in turn).
  const auto locate = [&](FloorCheck floor) {
    Harness h(q);
    auto skill = make_skill("locate_mark", params);
    CameraFrame frame;
    return h.run(*skill, 20, [&](int i) {
      h.perception = Perception{};
      h.perception.frame = &frame;
      Detection d;
      d.pixel_count = 400;
      d.floor = floor;
      d.floor.size_m = 0.039 + 0.001 * (i % 3 == 0 ? 0.0 : i % 3 == 1 ? 1.5 : 2.0);
      h.perception.detections = {d};
      FloorPoint p;
      p.point_m = centre;
      h.perception.target = p;
    });
  };
  FloorCheck whole;
  whole.checked = whole.whole = whole.from_outline = true;
  const SkillResult r = locate(whole);
  EXPECT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  EXPECT_NE(r.reason.find("(39.0..41.0 mm on the floor)"), std::string::npos) << r.reason;

  FloorCheck not_judged;
  not_judged.checked = true;
  not_judged.why = "its outline is not all mapped to the floor (out_of_range)";
  const SkillResult part = locate(not_judged);
  EXPECT_EQ(part.outcome, "unreachable") << part.reason;
  EXPECT_NE(part.reason.find("not judged the whole mark (its outline is not all mapped"),
            std::string::npos)
      << part.reason;

  const SkillResult unchecked = locate(FloorCheck{});
  EXPECT_EQ(unchecked.status, BehaviorStatus::succeeded) << unchecked.reason;
  EXPECT_EQ(unchecked.reason.find("on the floor"), std::string::npos) << unchecked.reason;
}

// Only frames whose detection holds still are averaged (steady_count_ratio, steady_centre_px): in
// the eval a ball the robot had pushed rolled across the near side of a mark, the detection
// shrank 4 % and moved 1.4 px per frame with the head still, and the average of five such frames
// was 3.6 mm off. Here the detection shrinks and moves for 8 frames (its floor point with it),
// then holds still on the truth: the target is the truth, from the still frames only.
TEST(LocateMark, AveragesOnlyFramesWhoseDetectionHoldsStill) {
  const Eigen::Vector3d truth = near_paw(Leg::RF, 0.01, -0.005);
  // Frame i's detection and floor point: moving until frame `still_from`, then still. `noise`
  // adds an alternating +-1 % count and +-0.2 px centre wobble (inside the defaults).
  const auto scene = [&](Harness& h, int i, int still_from, bool noise) {
    h.perception = Perception{};
    static CameraFrame frame;
    h.perception.frame = &frame;
    const int moving = std::max(0, still_from - i);
    Detection d;
    const double wobble = noise ? (i % 2 == 0 ? 1.0 : -1.0) : 0.0;
    d.pixel_count = static_cast<int>(std::lround(5000.0 * (1.0 + 0.04 * moving + 0.01 * wobble)));
    d.centre_px = Eigen::Vector2d(100.0 + 0.2 * wobble, 80.0 - 1.4 * moving);
    h.perception.detections = {d};
    FloorPoint p;
    p.point_m = truth + Eigen::Vector3d(0.0007 * moving, 0.0, 0.0);
    h.perception.target = p;
  };
  const std::map<std::string, ParamValue> params = {{"frames", std::int64_t{5}},
                                                    {"centre_tolerance_px", 0.0}};
  {
    Harness h(reach_stance());
    auto skill = make_skill("locate_mark", params);
    const SkillResult r = h.run(*skill, 100, [&](int i) { scene(h, i, 8, false); });
    ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
    EXPECT_EQ(h.tick_count, 13u);  // frames 8..12 are the first five still ones
    EXPECT_LT((h.blackboard.get(skills::key::kTarget) - truth).norm(), 1e-12);
    EXPECT_LT(h.blackboard.get(skills::key::kTargetSpread), 1e-12);
  }
  {
    // A wobble inside the tolerances is averaged at once.
    Harness h(reach_stance());
    auto skill = make_skill("locate_mark", params);
    const SkillResult r = h.run(*skill, 100, [&](int i) { scene(h, i, 0, true); });
    ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
    EXPECT_EQ(h.tick_count, 5u);
  }
  {
    // Never still: outcome unsteady once max_unsteady_s has passed since the first full window.
    Harness h(reach_stance());
    std::map<std::string, ParamValue> p = params;
    p["max_unsteady_s"] = 0.5;
    auto skill = make_skill("locate_mark", p);
    const SkillResult r = h.run(*skill, 1000, [&](int i) { scene(h, i, 100000, false); });
    EXPECT_EQ(r.outcome, "unsteady") << r.reason;
    EXPECT_NE(r.reason.find("does not hold still"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("steady_count_ratio"), std::string::npos) << r.reason;
    // The first full window is at tick 4 (t = 0.128 s); unsteady at the first tick past 0.5 s on.
    const double first_full_s = 4 * h.period;
    EXPECT_GT((h.tick_count - 1) * h.period, first_full_s + 0.5);
    EXPECT_LE((h.tick_count - 2) * h.period, first_full_s + 0.5);
  }
}

TEST(LocateMark, ReportsUnreachableWithTheReason) {
  Harness h(reach_stance());
  auto skill =
      make_skill("locate_mark", {{"frames", std::int64_t{1}}, {"centre_tolerance_px", 0.0}});
  CameraFrame frame;
  h.perception.frame = &frame;
  FloorPoint p;
  p.point_m = near_paw(Leg::LF, 0.35, 0.05);
  h.perception.target = p;
  const SkillResult r = h.tick(*skill, 0.0);
  EXPECT_EQ(r.outcome, "unreachable");
  EXPECT_NE(r.reason.find("neither front paw"), std::string::npos) << r.reason;
  EXPECT_FALSE(h.blackboard.has(skills::key::kLeg));
}

// The search's choice not seen from the locate pose nearest it (its point is off the mark's centre
// when the sweep saw only part of the mark at the image edge; in the eval a lookup-table config
// then ended `unreachable` with the mark in the zone): the next locate poses nearest it are tried,
// and the mark is located from one that sees it. Seen from none, `unreachable` with the reason.
TEST(LocateMark, TheSearchsChoiceNotSeenFromTheNearestLocatePoseIsLookedForFromTheNext) {
  const Eigen::Vector3d aim = near_paw(Leg::LF, 0.01, 0.0);
  // a: aiming at it (the nearest); b: another locate pose.
  const HeadAngles look = locate_mark::look_at(*model(), aim, HeadAngles{-1.0, 0.45, -0.2}, -0.2);
  const HeadAngles a{look.tilt_rad, look.pan_rad, -0.2},
      b{look.tilt_rad + 0.3, look.pan_rad - 0.3, -0.2};
  for (const bool seen_from_b : {true, false}) {
    JointVector start = reach_stance();
    set_head_angles(start, HeadAngles{-1.0, 0.45, -0.2});
    Harness h(start);
    h.blackboard.set(skills::key::kSearchAim, aim);
    h.blackboard.set(skills::key::kSearchAimReachable, true);
    auto skill =
        make_skill("locate_mark",
                   {{"max_missed_frames", std::int64_t{5}},
                    {"locate_poses_rad", std::vector<double>{a.tilt_rad, a.pan_rad, a.nod_rad,
                                                             b.tilt_rad, b.pan_rad, b.nod_rad}}});
    CameraFrame frame;
    std::vector<HeadAngles> visited;
    const auto same_pose = [](const HeadAngles& x, const HeadAngles& y, double tolerance_rad) {
      return std::fabs(x.tilt_rad - y.tilt_rad) <= tolerance_rad &&
             std::fabs(x.pan_rad - y.pan_rad) <= tolerance_rad &&
             std::fabs(x.nod_rad - y.nod_rad) <= tolerance_rad;
    };
    const auto at = [&](const HeadAngles& x) {
      const HeadAngles now = head_angles(h.sensors.joint_rad);
      return std::fabs(now.tilt_rad - x.tilt_rad) + std::fabs(now.pan_rad - x.pan_rad) +
                 std::fabs(now.nod_rad - x.nod_rad) <
             1e-9;
    };
    const SkillResult r = h.run(*skill, 3000, [&](int i) {
      h.perception = Perception{};
      frame.head = head_angles(h.sensors.joint_rad);
      h.perception.frame = &frame;
      for (const HeadAngles& x : {a, b})
        if (at(x) && (visited.empty() || !same_pose(visited.back(), x, 1e-9))) visited.push_back(x);
      // Seen (not mapped) from the sweep's pose on the first frame, then only from b.
      if (i == 0 || (seen_from_b && at(b))) {
        h.perception.detections = {seen_at(aim)};
        FloorPoint p;
        if (i == 0) {
          p.status = MappingStatus::pose_not_calibrated;
          p.reason = "no lookup table for this head";
        } else {
          p.point_m = aim;
        }
        h.perception.target = p;
      }
    });
    ASSERT_GE(visited.size(), 2u) << r.outcome << ": " << r.reason;
    EXPECT_TRUE(same_pose(visited[0], a, 1e-9)) << "the nearest pose first";
    EXPECT_TRUE(same_pose(visited[1], b, 1e-9));
    if (seen_from_b) {
      EXPECT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
      EXPECT_LT((h.blackboard.get(skills::key::kTarget) - aim).norm(), 1e-9);
    } else {
      EXPECT_EQ(r.outcome, "unreachable") << r.reason;
      // Not detected at the nearest pose (a): said so, with the mapper's word from the view
      // before the move quoted as such (not as if it were about pose a).
      EXPECT_NE(r.reason.find("the mark is not detected from the locate pose"), std::string::npos)
          << r.reason;
      EXPECT_NE(r.reason.find("(the mapper, when it last saw it: no lookup table for this head)"),
                std::string::npos)
          << r.reason;
      EXPECT_EQ(r.reason.find("outside the region the locate poses cover"), std::string::npos)
          << r.reason;
      EXPECT_EQ(h.blackboard.find(skills::key::kRuledOut), nullptr);
    }
  }
}

// The head held short of the locate pose (in the eval: pushing a box in front of the chest) maps
// nothing where the mapper maps only at its poses: the reason says where the head stopped, not
// that the mark lies outside the poses' region.
TEST(LocateMark, AHeadHeldShortOfTheLocatePoseIsSaidSo) {
  const Eigen::Vector3d aim = near_paw(Leg::LF, 0.01, 0.0);
  const HeadAngles look = locate_mark::look_at(*model(), aim, HeadAngles{-1.0, 0.45, -0.2}, -0.2);
  const HeadAngles pose{look.tilt_rad, look.pan_rad, -0.2};
  const double held_pan = pose.pan_rad - 0.2;
  JointVector start = reach_stance();
  set_head_angles(start, HeadAngles{pose.tilt_rad, pose.pan_rad - 0.4, -0.2});
  Harness h(start);
  h.blackboard.set(skills::key::kSearchAim, aim);
  h.blackboard.set(skills::key::kSearchAimReachable, true);
  auto skill = make_skill(
      "locate_mark",
      {{"max_missed_frames", std::int64_t{5}},
       {"locate_poses_rad", std::vector<double>{pose.tilt_rad, pose.pan_rad, pose.nod_rad}}});
  CameraFrame frame;
  const SkillResult r = h.run(*skill, 3000, [&](int) {
    HeadAngles now = head_angles(h.sensors.joint_rad);
    now.pan_rad = std::min(now.pan_rad, held_pan);
    set_head_angles(h.sensors.joint_rad, now);
    h.perception = Perception{};
    frame.head = now;
    h.perception.frame = &frame;
    h.perception.detections = {seen_at(aim)};
    FloorPoint p;
    p.status = MappingStatus::pose_not_calibrated;
    p.reason = "no lookup table for this head";
    h.perception.target = p;
  });
  EXPECT_EQ(r.outcome, "unreachable") << r.reason;
  const std::string stopped =
      fmt::format("the head stopped at ({:.2f}, {:.2f}, {:.2f}) rad, short of it", pose.tilt_rad,
                  held_pan, pose.nod_rad);
  EXPECT_NE(r.reason.find(stopped), std::string::npos) << r.reason;
  EXPECT_EQ(r.reason.find("outside the region the locate poses cover"), std::string::npos)
      << r.reason;
}

// A mark the mapper cannot map (a lookup table has no table for this pose): with fixed locate
// poses the head goes to the nearest one; if the mark is still not mapped there it lies outside
// the region those poses cover, so the outcome is `unreachable` (not `lost`, which would send
// the behaviour back to searching, to find the same mark again). Without poses it is `lost`.
TEST(LocateMark, AMarkTheLocatePosesCannotMapIsUnreachable) {
  const auto run = [](bool with_poses) {
    JointVector start = reach_stance();
    set_head_angles(start, HeadAngles{-1.0, 0.45, -0.2});
    Harness h(start);
    std::map<std::string, ParamValue> params = {{"max_missed_frames", std::int64_t{5}}};
    if (with_poses)
      params["locate_poses_rad"] = std::vector<double>{-1.30, 0.33, -0.2, -1.30, -0.33, -0.2};
    auto skill = make_skill("locate_mark", params);
    CameraFrame frame;
    const SkillResult r = h.run(*skill, 300, [&](int) {
      h.perception = Perception{};
      h.perception.frame = &frame;
      Detection d;
      d.centre_px = Eigen::Vector2d(103.5, 100.0);
      h.perception.detections = {d};
      FloorPoint p;
      p.status = MappingStatus::pose_not_calibrated;
      p.reason = "no lookup table for this head";
      h.perception.target = p;
    });
    return std::make_pair(r, head_angles(h.sensors.joint_rad));
  };
  const auto [with, head] = run(true);
  EXPECT_EQ(with.outcome, "unreachable") << with.reason;
  EXPECT_NE(with.reason.find("outside the region the locate poses cover"), std::string::npos)
      << with.reason;
  // With the mapper's own reason.
  EXPECT_NE(with.reason.find("(the mapper: no lookup table for this head)"), std::string::npos)
      << with.reason;
  // It went to the locate pose nearest the mark (pan +0.33: the mark is seen to the left).
  EXPECT_NEAR(head.tilt_rad, -1.30, 1e-9);
  EXPECT_NEAR(head.pan_rad, 0.33, 1e-9);
  EXPECT_NEAR(head.nod_rad, -0.2, 1e-9);
  const auto [without, unused] = run(false);
  (void)unused;
  EXPECT_EQ(without.outcome, "lost") << without.reason;
}

// A re-location starts at the fixed pose the first location was made from. A mark seen partly
// hidden there is looked at from another of the fixed poses: mapping at a fixed pose does not
// make the mapper one that maps anywhere (a lookup-table config was taken for one, re-aimed
// between its tables and mapped through a neighbouring table, 3-4 mm off).
TEST(LocateMark, AtAFixedPoseItLooksFromAnotherFixedPoseNotAReaim) {
  const HeadAngles first{-1.30, 0.33, -0.2}, other{-1.0, 0.45, -0.2};
  JointVector start = reach_stance();
  set_head_angles(start, first);
  Harness h(start);
  auto skill = make_skill(
      "locate_mark",
      {{"locate_poses_rad", std::vector<double>{first.tilt_rad, first.pan_rad, first.nod_rad,
                                                other.tilt_rad, other.pan_rad, other.nod_rad}}});
  const auto distance = [](const HeadAngles& a, const HeadAngles& b) {
    return std::max({std::fabs(a.tilt_rad - b.tilt_rad), std::fabs(a.pan_rad - b.pan_rad),
                     std::fabs(a.nod_rad - b.nod_rad)});
  };
  CameraFrame frame;
  const SkillResult r = h.run(*skill, 3000, [&](int) {
    h.perception = Perception{};
    h.perception.frame = &frame;
    const HeadAngles now = head_angles(h.sensors.joint_rad);
    Detection d;
    d.centre_px = Eigen::Vector2d(103.5, 79.5);
    d.pixel_count = 400;
    d.partly_hidden = distance(now, first) < 1e-9;  // hidden from the first pose
    h.perception.detections = {d};
    FloorPoint p;
    p.point_m = near_paw(Leg::LF, 0.04, 0.03);
    h.perception.target = p;
  });
  EXPECT_NE(r.status, BehaviorStatus::running) << r.reason;
  const HeadAngles end = head_angles(h.sensors.joint_rad);
  EXPECT_LT(distance(end, other), 1e-9)
      << "ended at " << end.tilt_rad << ", " << end.pan_rad << ", " << end.nod_rad;
}

// A mark mapped once and then no longer detected (a head move brought the leg in front of it, and
// a shape detector rejects what is left) is looked at from other head poses, at most
// max_view_changes of them, and then `unreachable` with the reason: not `lost`, which would send
// the behaviour back to the search that finds it again.
TEST(LocateMark, AMarkNoLongerDetectedIsLookedAtFromOtherPosesThenUnreachable) {
  JointVector start = reach_stance();
  set_head_angles(start, HeadAngles{-1.0, 0.45, -0.2});
  Harness h(start);
  auto skill = make_skill("locate_mark", {{"max_missed_frames", std::int64_t{5}},
                                          {"max_view_changes", std::int64_t{2}}});
  CameraFrame frame;
  const SkillResult r = h.run(*skill, 3000, [&](int i) {
    h.perception = Perception{};
    h.perception.frame = &frame;
    if (i > 0) return;  // seen on the first frame only
    const PinholeIntrinsics& k = model()->camera().intrinsics();
    Detection d;
    d.centre_px = Eigen::Vector2d(k.cx_px, k.cy_px);  // centred: no centring move
    h.perception.detections = {d};
    FloorPoint p;
    p.point_m = near_paw(Leg::LF, 0.04, 0.03);
    h.perception.target = p;
  });
  EXPECT_EQ(r.outcome, "unreachable") << r.reason;
  EXPECT_NE(r.reason.find("not detected"), std::string::npos) << r.reason;
  // Two other poses predicted to see it whole were tried, then max_view_changes ran out.
  EXPECT_NE(r.reason.find("each of the 3 head poses tried (max_view_changes 2)"), std::string::npos)
      << r.reason;
  const HeadAngles end = head_angles(h.sensors.joint_rad);
  EXPECT_GT(std::fabs(end.tilt_rad + 1.0) + std::fabs(end.pan_rad - 0.45), 0.05)
      << "the head looked from another pose before giving up";
}

TEST(ShiftWeight, PutsTheComInsideTheTriangleWithTheMarginWithoutMovingAFoot) {
  const JointVector start = reach_stance();
  Harness h(start);
  h.blackboard.set(skills::key::kLeg, Leg::LF);
  auto skill = make_skill("shift_weight", {{"margin_m", 0.015}, {"max_speed_rad_s", 0.6}});
  const SkillResult r = h.run(*skill, 1000);
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  const JointVector& end = h.sensors.joint_rad;
  // Balance on the three other feet, recomputed from the final joints.
  const Balance b = compute_balance(*model(), end, Leg::LF);
  EXPECT_GE(b.margin_m, 0.015 - 0.002);
  EXPECT_LT(compute_balance(*model(), start, Leg::LF).margin_m, 0.005);  // it was needed
  // A body translation: every foot moved by the same vector in the body frame (−shift).
  const auto before = skills::paw_contacts(*model(), start);
  const auto after = skills::paw_contacts(*model(), end);
  const Eigen::Vector3d shift = h.blackboard.get(skills::key::kShift);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT((after[i] - before[i] + shift).norm(), 1e-6) << "leg " << i;
  }
  EXPECT_GT(shift.norm(), 0.01);
  EXPECT_LE(h.worst_speed_ratio(start, 0.6), 1.0 + 1e-9);
}

// The shift is the one locate_mark's paw decision predicts (check_paw_reach on the measured
// joints): with the servos sagging (the measured joints off the commanded ones), a shift planned
// on the commanded joints is another one, and a mark at the edge of the paw's reach that the
// decision reached is then out of it.
TEST(ShiftWeight, ShiftsByWhatThePawDecisionPredictedFromTheMeasuredJoints) {
  const JointVector commanded = reach_stance();
  // The front knees sag under the head's weight.
  const auto sagged = [](JointVector q) {
    for (const Leg l : {Leg::LF, Leg::RF}) q[index_of(leg_joint(l, 2))] += 0.03;
    return q;
  };
  const JointVector measured = sagged(commanded);
  Harness h(measured);
  h.blackboard.set(skills::key::kCommanded, commanded);
  h.blackboard.set(skills::key::kLeg, Leg::LF);
  const LegSolver& solver = *h.stages.leg_solver("left_front");
  skills::ReachPathRequest path;
  const skills::PawReach predicted = skills::check_paw_reach(
      *model(), solver, measured, Leg::LF, near_paw(Leg::LF, 0.015, 0.01), 0.015, path, false);
  ASSERT_TRUE(predicted.ok) << predicted.reason;
  auto skill = make_skill("shift_weight", {{"margin_m", 0.015}});
  // Every tick the encoders read the command plus the sag.
  const SkillResult r = h.run(*skill, 1000, [&](int tick) {
    if (tick > 0) h.sensors.joint_rad = sagged(h.sensors.joint_rad);
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  const Eigen::Vector3d shift = h.blackboard.get(skills::key::kShift);
  EXPECT_LT((shift - predicted.balance.shift_m).norm(), 1e-9)
      << shift.transpose() << " vs " << predicted.balance.shift_m.transpose();
  // The commanded joints would have given another shift (so this can fail).
  EXPECT_GT((shift_for_lift(*model(), commanded, Leg::LF).shift_m - shift).norm(), 5e-4);
}

// What locate_mark leaves on the blackboard for a reach of LF to `target`, located at `start`,
// with a reach path pressing `press_m` below the floor; all but the key named `skip`.
void locate_for_lf(Harness& h, const JointVector& start, const Eigen::Vector3d& target,
                   double press_m = 0.002, const std::string& skip = "", double spread_m = 0.0) {
  const auto set = [&](const auto& key, const auto& value) {
    if (key.name() != skip) h.blackboard.set(key, value);
  };
  set(skills::key::kTarget, target);
  set(skills::key::kTargetSpread, spread_m);
  set(skills::key::kFeetAtLocate, skills::paw_contacts(*model(), start));
  set(skills::key::kLeg, Leg::LF);
  set(skills::key::kSolver, std::string("left_front"));
  skills::ReachPathRequest path;
  path.lift_m = 0.03;
  path.press_m = press_m;
  set(skills::key::kPath, path);
}

TEST(ReachPaw, PutsTheContactPointOnTheMarkAfterTheShift) {
  const JointVector start = reach_stance();
  Harness h(start);
  const Eigen::Vector3d target = near_paw(Leg::LF, 0.015, 0.01);
  locate_for_lf(h, start, target, 0.0);
  auto shift = make_skill("shift_weight");
  ASSERT_EQ(h.run(*shift, 1000).status, BehaviorStatus::succeeded);
  const JointVector shifted = h.sensors.joint_rad;
  const Eigen::Vector3d shift_m = h.blackboard.get(skills::key::kShift);
  h.sent.clear();
  auto reach = make_skill("reach_paw");
  double highest = -1.0;
  const Stance stance = compute_stance(*model(), shifted);
  const SkillResult r = h.run(*reach, 2000, [&](int) {
    const Eigen::Vector3d c =
        model()->foot_point(Leg::LF, leg_angles(h.sensors.joint_rad, Leg::LF), FootPoint::contact);
    highest = std::max(highest, stance.floor.normal.dot(c) - stance.floor.offset_m);
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  // The floor point moved by −shift in the body frame; the contact point must be on it.
  const Eigen::Vector3d expected = target - shift_m;
  const Eigen::Vector3d contact =
      model()->foot_point(Leg::LF, leg_angles(h.sensors.joint_rad, Leg::LF), FootPoint::contact);
  EXPECT_LT((contact - expected).norm(), 1e-4)
      << contact.transpose() << " vs " << expected.transpose();
  EXPECT_NEAR(highest, 0.03, 0.002);  // it lifted to the hover height
  EXPECT_LE(h.worst_speed_ratio(shifted, 0.8), 1.0 + 1e-9);
  // Only the reaching leg moved.
  for (Leg l : {Leg::RF, Leg::LH, Leg::RH}) {
    EXPECT_LT((leg_angles(h.sensors.joint_rad, l) - leg_angles(shifted, l)).norm(), 1e-12);
  }
}

// A sagging servo: the LF joints measure a constant offset from what is commanded (as a loaded
// position servo settles off its target). With the tracking correction the measured contact
// point ends on the mark; without it, off by the offset's effect.
TEST(ReachPaw, TrackingCorrectionPutsTheMeasuredContactOnTheMark) {
  const LegAngles sag(0.02, -0.01, 0.015);
  const auto run = [&](double gain) {
    const JointVector start = reach_stance();
    Harness h(start);
    const Eigen::Vector3d target = near_paw(Leg::LF, 0.015, 0.01);
    locate_for_lf(h, start, target, 0.0);
    auto shift = make_skill("shift_weight");
    EXPECT_EQ(h.run(*shift, 1000).status, BehaviorStatus::succeeded);
    const Eigen::Vector3d expected = target - h.blackboard.get(skills::key::kShift);
    auto reach = make_skill("reach_paw", {{"track_gain", gain}});
    const SkillResult r = h.run(*reach, 3000, [&](int) {
      set_leg_angles(h.sensors.joint_rad, Leg::LF, leg_angles(h.sensors.joint_rad, Leg::LF) + sag);
    });
    EXPECT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
    // What the encoders measured last (commanded + sag), through the model's forward kinematics.
    const LegAngles measured = leg_angles(h.sensors.joint_rad, Leg::LF) + sag;
    const Eigen::Vector3d contact = model()->foot_point(Leg::LF, measured, FootPoint::contact);
    return (contact - expected).head<2>().norm();
  };
  const double without = run(0.0), with = run(0.15);
  std::printf("[ tracking ] sag leaves the contact %.2f mm off; corrected %.2f mm\n", without * 1e3,
              with * 1e3);
  EXPECT_GT(without, 0.002);
  EXPECT_LT(with, 0.0006);
}

// reach_paw plans its path on the floor the measured joints give, as locate_mark's check does
// (check_paw_reach from the measured joints): under load the servos sag, and the commanded
// posture's floor is tilted from the real one. A target at the edge of the leg's reach that the
// check reaches from the measured joints but the commanded floor puts out of reach (a lookup-table
// eval mark at the zone's front edge ended `unreachable` so) is reached.
TEST(ReachPaw, PlansOnTheFloorTheMeasuredJointsGive) {
  const JointVector start = reach_stance();
  Harness h(start);
  locate_for_lf(h, start, near_paw(Leg::LF, 0.015, 0.01));
  auto shift = make_skill("shift_weight");
  ASSERT_EQ(h.run(*shift, 1000).status, BehaviorStatus::succeeded);
  const JointVector commanded = h.sensors.joint_rad;
  // The hind knees sag under the shifted weight: the body pitches over the floor.
  JointVector measured = commanded;
  for (const Leg l : {Leg::LH, Leg::RH}) measured[index_of(leg_joint(l, 2))] += 0.03;
  const LegSolver& solver = *h.stages.leg_solver("left_front");
  skills::ReachPathRequest path;
  path.lift_m = 0.03;
  path.press_m = 0.002;
  const auto plan_on = [&](const JointVector& floor_from, const Eigen::Vector3d& target) {
    skills::ReachPathRequest r = path;
    r.start_rad = leg_angles(commanded, Leg::LF);
    r.floor_normal = skills::standing_floor_normal(*model(), floor_from, Leg::LF);
    r.target_m = target;
    r.ball_radius_m = model()->ball_radius_m();
    return skills::plan_reach_path(solver, r).ok();
  };
  // Around the paw (every 10 degrees), the farthest target (0.5 mm steps) the check reaches from
  // the measured joints; the first of these the commanded floor puts out of reach.
  const Stance floor = compute_stance(*model(), measured, {false, true, true, true});
  const Eigen::Vector3d paw = skills::paw_contacts(*model(), commanded)[0];
  std::optional<Eigen::Vector3d> target;
  for (int deg = 0; deg < 360 && !target; deg += 10) {
    const double a = deg * M_PI / 180.0;
    Eigen::Vector3d edge = Eigen::Vector3d::Zero();
    for (double d = 0.0; d < 0.15; d += 0.0005) {
      Eigen::Vector3d p = paw + d * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      p -= (floor.floor.normal.dot(p) - floor.floor.offset_m) * floor.floor.normal;
      if (!skills::check_paw_reach(*model(), solver, measured, Leg::LF, p, 0.015, path, true).ok)
        break;
      edge = p;
    }
    if (edge.norm() > 0.0 && plan_on(measured, edge) && !plan_on(commanded, edge)) target = edge;
  }
  ASSERT_TRUE(target) << "no target where the sag matters";
  h.sensors.joint_rad = measured;
  h.blackboard.set(skills::key::kCommanded, commanded);
  h.blackboard.set(skills::key::kTarget, *target);
  h.blackboard.set(skills::key::kFeetAtLocate, skills::paw_contacts(*model(), measured));
  auto reach = make_skill("reach_paw");
  const SkillResult r = h.run(*reach, 3000);
  EXPECT_NE(r.outcome, "unreachable") << r.reason;
  EXPECT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
}

// reach_paw says succeeded only when its own measurement justifies it: the measured contact
// point's distance to the mark plus the location's uncertainty (the located frames' spread and
// the mapper floor) within success_tolerance_m. A perfect robot with a noisy location, and a
// sagging one without the tracking correction, must say `missed`, with the numbers.
TEST(ReachPaw, SaysMissedWhenItsOwnMeasurementCannotJustifySuccess) {
  const auto reach_with = [](double spread_m, const std::map<std::string, ParamValue>& params,
                             const LegAngles& sag) {
    const JointVector start = reach_stance();
    Harness h(start);
    const Eigen::Vector3d target = near_paw(Leg::LF, 0.015, 0.01);
    locate_for_lf(h, start, target, 0.0, "", spread_m);
    auto shift = make_skill("shift_weight");
    EXPECT_EQ(h.run(*shift, 1000).status, BehaviorStatus::succeeded);
    const Eigen::Vector3d expected = target - h.blackboard.get(skills::key::kShift);
    auto reach = make_skill("reach_paw", params);
    const SkillResult r = h.run(*reach, 3000, [&](int) {
      set_leg_angles(h.sensors.joint_rad, Leg::LF, leg_angles(h.sensors.joint_rad, Leg::LF) + sag);
    });
    const LegAngles measured = leg_angles(h.sensors.joint_rad, Leg::LF) + sag;
    const double error =
        (model()->foot_point(Leg::LF, measured, FootPoint::contact) - expected).head<2>().norm();
    return std::make_pair(r, error);
  };
  const LegAngles none = LegAngles::Zero();
  // Perfect robot, frames spread 2 mm: 0 + 2 + 3 (mapper floor) <= 6 mm.
  const auto [ok, ok_error] = reach_with(0.002, {}, none);
  EXPECT_EQ(ok.outcome, "succeeded") << ok.reason;
  EXPECT_LT(ok_error, 1e-4);
  EXPECT_NE(ok.reason.find("uncertainty 5.0 mm"), std::string::npos) << ok.reason;
  // Spread 4 mm: 0 + 4 + 3 > 6 mm, though the paw is on the located point.
  const auto [spread, spread_error] = reach_with(0.004, {}, none);
  EXPECT_EQ(spread.outcome, "missed") << spread.reason;
  EXPECT_EQ(spread.status, BehaviorStatus::failed);
  EXPECT_LT(spread_error, 1e-4);
  EXPECT_NE(spread.reason.find("located frames' spread 4.0 mm"), std::string::npos)
      << spread.reason;
  EXPECT_NE(spread.reason.find("exceeds the tolerance 6.0 mm"), std::string::npos) << spread.reason;
  // A sagging servo, no tracking correction: the verdict follows the independently computed
  // contact error (forward kinematics of the measured joints) against the tolerance.
  const LegAngles sag(0.02, -0.01, 0.015);
  for (const double tolerance : {0.004, 0.012}) {
    const auto [r, error] =
        reach_with(0.0, {{"track_gain", 0.0}, {"success_tolerance_m", tolerance}}, sag);
    EXPECT_GT(error, 0.002);
    EXPECT_EQ(r.outcome, error + 0.003 > tolerance ? "missed" : "succeeded")
        << "error " << error * 1e3 << " mm, tolerance " << tolerance * 1e3 << ": " << r.reason;
  }
}

// A re-location that moves the mark (two looks that disagree) adds that move to the uncertainty:
// a perfect robot on the located point, frames not spread: 0 + 3 (mapper floor) + 2 <= 6 mm
// succeeds, + 4 mm does not.
TEST(ReachPaw, ARelocationThatMovedTheMarkCountsInTheUncertainty) {
  const auto reach_after = [](double change_m) {
    const JointVector start = reach_stance();
    Harness h(start);
    locate_for_lf(h, start, near_paw(Leg::LF, 0.015, 0.01), 0.0);
    h.blackboard.set(skills::key::kRelocateChange, change_m);
    auto shift = make_skill("shift_weight");
    EXPECT_EQ(h.run(*shift, 1000).status, BehaviorStatus::succeeded);
    auto reach = make_skill("reach_paw");
    return h.run(*reach, 3000);
  };
  const SkillResult small = reach_after(0.002);
  EXPECT_EQ(small.outcome, "succeeded") << small.reason;
  EXPECT_NE(small.reason.find("uncertainty 5.0 mm"), std::string::npos) << small.reason;
  EXPECT_NE(small.reason.find("re-location's change 2.0 mm"), std::string::npos) << small.reason;
  const SkillResult large = reach_after(0.004);
  EXPECT_EQ(large.outcome, "missed") << large.reason;
  EXPECT_NE(large.reason.find("exceeds the tolerance 6.0 mm"), std::string::npos) << large.reason;
}

// Re-locating (keep_paw), locate_mark writes how far its location is from the previous one
// carried along with the three standing feet; computed here from the definition: the previous
// point plus the mean move of the feet other than the chosen paw (LF). A first location writes 0.
TEST(LocateMark, ARelocationWritesHowFarItMovedTheMark) {
  const JointVector now = reach_stance();
  Harness h(now);
  const Eigen::Vector3d seen = near_paw(Leg::LF, 0.015, 0.01);
  // The previous location, made with the body 6 mm further back over the feet.
  std::array<Eigen::Vector3d, 4> feet_then = skills::paw_contacts(*model(), now);
  for (auto& f : feet_then) f += Eigen::Vector3d(0.006, 0.0, 0.0);
  const Eigen::Vector3d before = seen + Eigen::Vector3d(0.009, 0.002, 0.0);
  h.blackboard.set(skills::key::kTarget, before);
  h.blackboard.set(skills::key::kFeetAtLocate, feet_then);
  h.blackboard.set(skills::key::kLeg, Leg::LF);
  auto skill =
      make_skill("locate_mark",
                 {{"frames", std::int64_t{1}}, {"centre_tolerance_px", 0.0}, {"keep_paw", true}});
  CameraFrame frame;
  const SkillResult r = h.run(*skill, 10, [&](int) {
    h.perception = Perception{};
    h.perception.frame = &frame;
    h.perception.detections = {seen_at(seen)};  // within aim_radius_m of the previous location
    FloorPoint p;
    p.point_m = seen;
    h.perception.target = p;
  });
  ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
  const auto feet_now = skills::paw_contacts(*model(), now);
  Eigen::Vector3d moved = Eigen::Vector3d::Zero();
  for (const Leg l : {Leg::RF, Leg::LH, Leg::RH})
    moved += (feet_now[static_cast<std::size_t>(l)] - feet_then[static_cast<std::size_t>(l)]) / 3.0;
  const Eigen::Vector3d carried = before + moved;  // (−6 mm in x: 3 mm ahead of `seen`)
  EXPECT_NEAR(h.blackboard.get(skills::key::kRelocateChange), (seen - carried).head<2>().norm(),
              1e-12);
  EXPECT_NEAR(h.blackboard.get(skills::key::kRelocateChange), std::hypot(0.003, 0.002), 1e-9);
  // A first location (no keep_paw) writes 0.
  auto first =
      make_skill("locate_mark", {{"frames", std::int64_t{1}}, {"centre_tolerance_px", 0.0}});
  ASSERT_EQ(h.run(*first, 10,
                  [&](int) {
                    h.perception = Perception{};
                    h.perception.frame = &frame;
                    FloorPoint p;
                    p.point_m = seen;
                    h.perception.target = p;
                  })
                .status,
            BehaviorStatus::succeeded);
  EXPECT_EQ(h.blackboard.get(skills::key::kRelocateChange), 0.0);
}
}  // namespace
}  // namespace pawprint

namespace pawprint {
namespace {

// A mark 30 mm inside the LF paw's line and 20 mm ahead (body frame; the (0.109, 0.039) world
// mark of eval seed 1): the ball's final position is reachable after the balance shift, so the
// end-point check alone accepted it; but every lift → hover path leaves the leg's limits. The
// expectation is recomputed here with the model's exact IK along the straight hover line.
TEST(LocateMark, RejectsAPawWhoseHoverPathLeavesTheLimits) {
  Stages stages({{"left_front", "LF"}, {"right_front", "RF"}});
  const JointVector q = reach_stance();
  const Eigen::Vector3d target = near_paw(Leg::LF, 0.020, -0.030);
  const PawChoice end_point_only = choose_reaching_paw(*model(), q, target, 0.015);
  ASSERT_TRUE(end_point_only.options[0].usable) << end_point_only.options[0].reason;
  // Independent: at every hover height reach_paw may use (30 down to 10 mm), some point of the
  // hover line from above the paw to above the target has no IK solution inside the limits.
  const LiftShift& shift = end_point_only.options[0].balance;
  const Eigen::Vector3d n = shift.stance.floor.normal;
  const Eigen::Vector3d start =
      model()->foot_point(Leg::LF, leg_angles(q, Leg::LF), FootPoint::ball_centre) - shift.shift_m;
  const Eigen::Vector3d ball = target - shift.shift_m + model()->ball_radius_m() * n;
  for (double h = 0.03; h >= 0.0099; h -= 0.005) {
    bool blocked = false;
    for (double s = 0.0; s <= 1.0 && !blocked; s += 0.01) {
      const Eigen::Vector3d p = start + h * n + s * (ball - start);
      blocked =
          !model()->solve_leg(Leg::LF, p, FootPoint::ball_centre, leg_angles(q, Leg::LF)).ok();
    }
    EXPECT_TRUE(blocked) << "hover at " << h << " m is solvable";
  }
  const auto d = skills::decide_paw(*model(), stages, q, target, 0.015);
  EXPECT_FALSE(d.leg) << d.reason;
  EXPECT_NE(d.reason.find("LF: reach instance 'left_front': the hover segment"), std::string::npos)
      << d.reason;
}

TEST(LocateMark, AcceptsTheBandAndRejectsJustBeyondIt) {
  Stages stages({{"left_front", "LF"}, {"right_front", "RF"}});
  const JointVector q = reach_stance();
  const auto inside = skills::decide_paw(*model(), stages, q, near_paw(Leg::RF, 0.015, 0.0), 0.015);
  ASSERT_TRUE(inside.leg) << inside.reason;
  EXPECT_EQ(*inside.leg, Leg::RF);
  EXPECT_NE(inside.reason.find("whole path checked"), std::string::npos) << inside.reason;
  // 35 mm ahead of the paw: beyond the leg's reach after the shift (end point already fails).
  const auto beyond = skills::decide_paw(*model(), stages, q, near_paw(Leg::RF, 0.035, 0.0), 0.015);
  EXPECT_FALSE(beyond.leg) << beyond.reason;
  EXPECT_NE(beyond.reason.find("neither front paw"), std::string::npos) << beyond.reason;
}

// --- the blackboard and the skills' ports -------------------------------------------------------

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Blackboard, ATypeChangeIsAnErrorThatNamesBothTypesReadably) {
  Blackboard b;
  b.set(skills::key::kTarget, Eigen::Vector3d(1, 2, 3));
  const Key<int> as_int("mark.target_m");
  EXPECT_EQ(error_of([&] { b.set(as_int, 3); }),
            "blackboard key 'mark.target_m' holds a Eigen::Vector3d; cannot set it to a int (one "
            "key, one type)");
  EXPECT_EQ(error_of([&] { (void)b.get(as_int); }),
            "blackboard key 'mark.target_m' holds a Eigen::Vector3d, not the int asked for");
  EXPECT_EQ(error_of([&] { (void)b.has(as_int); }),
            "blackboard key 'mark.target_m' holds a Eigen::Vector3d, not the int asked for");
  // The value is untouched, and the type outlives it: erase and clear keep it.
  EXPECT_EQ(b.get(skills::key::kTarget), Eigen::Vector3d(1, 2, 3));
  b.erase(skills::key::kTarget);
  EXPECT_FALSE(b.has(skills::key::kTarget));
  EXPECT_EQ(error_of([&] { b.set(as_int, 3); }),
            "blackboard key 'mark.target_m' is a Eigen::Vector3d (set earlier); cannot set it to "
            "a int (one key, one type)");
  b.set(skills::key::kLeg, Leg::RF);
  b.clear();
  EXPECT_EQ(error_of([&] { b.set(Key<std::string>("reach.leg"), "RF"); }),
            "blackboard key 'reach.leg' is a pawprint::Leg (set earlier); cannot set it to a "
            "std::string (one key, one type)");
  b.set(skills::key::kLeg, Leg::LF);  // the same type again is fine
  EXPECT_EQ(b.get(skills::key::kLeg), Leg::LF);
}

TEST(Blackboard, GetOfAMissingKeyNamesItItsTypeAndThePresentKeys) {
  Blackboard b;
  EXPECT_EQ(error_of([&] { (void)b.get(skills::key::kLeg); }),
            "blackboard has no key 'reach.leg' (a pawprint::Leg; present: none)");
  b.set(skills::key::kSolver, "left_front");
  b.set(skills::key::kMargin, 0.01);
  EXPECT_EQ(error_of([&] { (void)b.get(skills::key::kFeetAtLocate); }),
            "blackboard has no key 'mark.feet_m' (a std::array<Eigen::Vector3d, 4>; present: "
            "balance.margin_m, reach.solver)");
  EXPECT_EQ(b.find(skills::key::kLeg), nullptr);
  EXPECT_EQ(b.keys(), (std::vector<std::string>{"balance.margin_m", "reach.solver"}));
  EXPECT_EQ(b.type_name("reach.solver"), "std::string");
}

TEST(Blackboard, KeyTypeNamesAreReadable) {
  EXPECT_EQ(skills::key::kCommanded.type_name(),
            "std::array<double, " + std::to_string(kJointCount) + ">");
  EXPECT_EQ(skills::key::kPixel.type_name(), "Eigen::Vector2d");
  EXPECT_EQ(skills::key::kPath.type_name(), "pawprint::skills::ReachPathRequest");
  EXPECT_EQ(Key<std::vector<double>>("x").type_name(),
            "std::vector<double, std::allocator<double> >");
  EXPECT_EQ(Key<Leg>("x").type_name(), "pawprint::Leg");
}

SkillPorts ports_of(const std::string& skill) {
  return Registry::instance().find(Skill::kStage, skill)->ports();
}

// After `skill` ran (and succeeded) on `board`, which held the keys `before` when it started:
// every key it added is one it declares to write, with the declared type, and every key it
// declares to write whenever it succeeds is there.
void expect_writes_match_ports(const std::string& skill, const std::vector<std::string>& before,
                               const Blackboard& board) {
  const SkillPorts ports = ports_of(skill);
  const std::vector<std::string> keys = board.keys();
  for (const std::string& k : keys) {
    if (std::find(before.begin(), before.end(), k) != before.end()) continue;
    const SkillPort* port = ports.find(k, PortAccess::write);
    ASSERT_NE(port, nullptr) << skill << " wrote '" << k << "', which it does not declare";
    EXPECT_EQ(port->type, board.type_name(k)) << skill << ": " << k;
  }
  for (const SkillPort& p : ports.list()) {
    if (p.access == PortAccess::write && p.required) {
      EXPECT_NE(std::find(keys.begin(), keys.end(), p.key), keys.end())
          << skill << " succeeded without writing '" << p.key << "'";
    }
  }
}

TEST(SkillPorts, EverySkillWritesExactlyTheKeysItDeclares) {
  {
    Harness h(crouched());
    auto skill = make_skill("go_to_posture");
    ASSERT_EQ(h.run(*skill, 4000).status, BehaviorStatus::succeeded);
    expect_writes_match_ports("go_to_posture", {}, h.blackboard);
  }
  {
    Harness h(reach_stance());
    auto skill = make_skill("head_sweep", {{"confirm_frames", std::int64_t{2}}});
    CameraFrame frame;
    const Detection d = seen_at(near_paw(Leg::RF, 0.01, -0.005));
    const SkillResult r = h.run(*skill, 10, [&](int) {
      h.perception = Perception{};
      h.perception.frame = &frame;
      h.perception.detections = {d};
    });
    ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
    expect_writes_match_ports("head_sweep", {}, h.blackboard);
  }
  Harness h(reach_stance());
  {
    auto skill =
        make_skill("locate_mark", {{"frames", std::int64_t{2}}, {"centre_tolerance_px", 0.0}});
    CameraFrame frame;
    const SkillResult r = h.run(*skill, 10, [&](int) {
      h.perception = Perception{};
      h.perception.frame = &frame;
      FloorPoint p;
      p.point_m = near_paw(Leg::LF, 0.015, 0.01);
      h.perception.target = p;
    });
    ASSERT_EQ(r.status, BehaviorStatus::succeeded) << r.reason;
    expect_writes_match_ports("locate_mark", {}, h.blackboard);
    // What it checked is what reach_paw will execute.
    EXPECT_EQ(h.blackboard.get(skills::key::kPath).lift_m, 0.03);
    EXPECT_EQ(h.blackboard.get(skills::key::kPath).press_m, 0.002);
  }
  for (const char* name : {"shift_weight", "reach_paw"}) {
    const std::vector<std::string> before = h.blackboard.keys();
    auto skill = make_skill(name);
    h.perception = Perception{};
    const SkillResult r = h.run(*skill, 3000);
    ASSERT_EQ(r.status, BehaviorStatus::succeeded) << name << ": " << r.reason;
    expect_writes_match_ports(name, before, h.blackboard);
  }
  {
    Harness w(reach_stance());
    auto skill = make_skill("wait", {{"duration_s", 0.0}});
    ASSERT_EQ(w.run(*skill, 5).status, BehaviorStatus::succeeded);
    expect_writes_match_ports("wait", {}, w.blackboard);
    EXPECT_TRUE(w.blackboard.keys().empty());
  }
}

// Every key a skill declares as required is one it cannot do without: missing, the skill fails
// naming it (and nothing else it reads is required).
TEST(SkillPorts, RequiredReadsAreReallyRequired) {
  const JointVector start = reach_stance();
  const Eigen::Vector3d target = near_paw(Leg::LF, 0.015, 0.01);
  for (const char* name : {"shift_weight", "reach_paw"}) {
    int required = 0;
    const SkillPorts ports = ports_of(name);
    for (const SkillPort& p : ports.list()) {
      if (p.access != PortAccess::read || !p.required) continue;
      ++required;
      Harness h(start);
      locate_for_lf(h, start, target, 0.002, p.key);
      auto skill = make_skill(name);
      EXPECT_NE(
          error_of([&] { h.tick(*skill, 0.0); }).find("blackboard has no key '" + p.key + "'"),
          std::string::npos)
          << name << " without " << p.key;
    }
    EXPECT_EQ(required, std::string(name) == "shift_weight" ? 1 : 6) << name;
    // With all of them it does not fail for want of a key.
    Harness h(start);
    locate_for_lf(h, start, target);
    auto skill = make_skill(name);
    EXPECT_EQ(error_of([&] { h.tick(*skill, 0.0); }), "(no error)") << name;
  }
  // The other skills require nothing.
  for (const char* name : {"go_to_posture", "head_sweep", "locate_mark", "wait"}) {
    const SkillPorts ports = ports_of(name);
    for (const SkillPort& p : ports.list()) {
      EXPECT_FALSE(p.access == PortAccess::read && p.required) << name << " requires " << p.key;
    }
  }
}

}  // namespace
}  // namespace pawprint
