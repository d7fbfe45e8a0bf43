// SPDX-License-Identifier: Apache-2.0
// reach_paw: lifts the paw in `reach.leg` straight up (along the floor normal), moves it above
// the mark, and lowers it until the ball's contact point is on the mark; each leg of the path a
// straight line of the ball centre, eased in and out, solved with the configured reach instance
// every tick and rate-limited. The mark was located before the balance shift, so it is first
// re-anchored to the three standing feet (which do not move on the floor): target now = target at
// locate + (their centroid now − their centroid then), from the measured joints. On the floor it
// corrects for its own tracking error (servo sag under load): the measured contact point, from
// the joint encoders, is steered onto the mark (track_gain, at most max_correction_m).
// At the end it judges itself: succeeded only if the measured contact point's distance to the
// re-anchored mark plus the location's uncertainty (the spread of the frames locate_mark averaged,
// blackboard mark.target_spread_m, plus the stated mapper floor mapper_floor_m, plus how far a
// re-location moved the mark, mark.relocate_change_m) is within
// success_tolerance_m; otherwise `missed`, with those numbers in the reason.
// Outcomes: succeeded, missed, unreachable (the solver fails along the path).
#include <algorithm>
#include <cstdio>
#include <vector>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/reach_path.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint::reach_paw {
namespace {

struct ReachPawSettings {
  double max_speed_rad_s = 0.8;
  double track_gain = 0.15;
  double max_correction_m = 0.006;
  double hold_s = 0.5;
  double success_tolerance_m = 0.006;
  double mapper_floor_m = 0.003;
};

class ReachPaw final : public Skill {
 public:
  static SettingsSchema<ReachPawSettings> settings_schema() {
    using S = ReachPawSettings;
    SettingsSchema<S> s;
    s.number("max_speed_rad_s", &S::max_speed_rad_s, "fastest any leg joint moves")
        .range(0.01, 10.0);
    s.number("track_gain", &S::track_gain,
             "on the floor, per-tick gain of the correction that moves the commanded contact "
             "point until the measured one (joint encoders) is on the mark; 0: off")
        .range(0.0, 1.0);
    s.number("max_correction_m", &S::max_correction_m, "largest such correction").range(0.0, 0.02);
    s.number("hold_s", &S::hold_s, "hold the paw on the mark this long before succeeding")
        .range(0.0, 60.0);
    s.number(
         "success_tolerance_m", &S::success_tolerance_m,
         "succeed only if the measured contact point (joint encoders) is within this of the "
         "re-anchored mark after adding the location's uncertainty (the located frames' "
         "spread, mapper_floor_m and how far a re-location moved the mark); else outcome missed")
        .range(0.0, 0.05);
    s.number("mapper_floor_m", &S::mapper_floor_m,
             "the location error the spread of the frames cannot show (the mapping's systematic "
             "error), added to the uncertainty; default: the calibration mapping's ~3 mm "
             "(docs/reach_mark.md)")
        .range(0.0, 0.05);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "lift the chosen paw, move it above the mark and lower its contact point onto it; "
           "outcomes: succeeded, missed (its own measurement plus the location's uncertainty "
           "exceeds success_tolerance_m), unreachable";
  }
  static SkillPorts ports() {
    return SkillPorts()
        .reads(skills::key::kLeg, "the paw that reaches")
        .reads(skills::key::kSolver, "the reach instance that solves for it")
        .reads(skills::key::kTarget, "the mark's floor point when it was located")
        .reads(skills::key::kFeetAtLocate, "the paw contact points then (to re-anchor the mark)")
        .reads(skills::key::kTargetSpread,
               "the spread of the located frames: part of the uncertainty of its success check")
        .may_read(skills::key::kRelocateChange,
                  "how far a re-location moved the mark: added to the uncertainty of its success "
                  "check")
        .reads(skills::key::kPath,
               "the reach path locate_mark checked: its lift_m (hover height, lowered in 5 mm "
               "steps to min_lift_m where the leg's limits need it) and press_m (how far below "
               "the floor the last target is)")
        .may_read(skills::key::kCommanded,
                  "starts from the joints last commanded (the measured ones if none was)")
        .writes(skills::key::kCommanded, "the joints it commands, every tick");
  }

  SkillResult tick(SkillTick& t) override {
    const RobotModel& model = skills::robot_of(*this);
    if (!planned_) {
      if (auto failure = plan(t, model)) return *failure;
      planned_ = true;
    }
    JointVector sent = skills::commanded_joints(t);
    const LegAngles current = leg_angles(sent, leg_);
    if (segment_ < waypoints_.size()) {
      const double local = t.time_in_state_s - segment_start_s_;
      const double s = smoothstep(local / durations_[segment_]);
      const Eigen::Vector3d from = segment_ == 0 ? start_ball_ : waypoints_[segment_ - 1];
      const Eigen::Vector3d p = from + s * (waypoints_[segment_] - from);
      const IkResult r = solver_->solve(p, FootPoint::ball_centre, current);
      if (!r.ok()) {
        return SkillResult::failed("unreachable", "the path leaves the leg's reach (" +
                                                      std::string(ik_status_name(r.status)) + ")");
      }
      JointVector q = sent;
      set_leg_angles(q, leg_, r.angles_rad);
      sent = skills::send_joints(t, model, q, leg_joints(), settings_.max_speed_rad_s,
                                 context().instance);
      if (s >= 1.0 && (leg_angles(sent, leg_) - r.angles_rad).cwiseAbs().maxCoeff() < 1e-6) {
        ++segment_;
        segment_start_s_ = t.time_in_state_s;
      }
      return SkillResult::running();
    }
    // On the floor: close the loop on the encoders. The loaded servos leave the paw off its
    // command; move the command (integrally, bounded) until the measured contact point is on
    // the mark re-anchored to the measured standing feet.
    double error_m = 0.0;
    if (settings_.track_gain > 0.0) {
      const JointVector& measured = t.tick.sensors.joint_rad;
      const Eigen::Vector3d n = skills::standing_floor_normal(model, measured, leg_);
      const Eigen::Vector3d contact =
          model.foot_point(leg_, leg_angles(measured, leg_), FootPoint::ball_centre) -
          model.ball_radius_m() * n;
      Eigen::Vector3d e = reanchored_target(model, measured) - contact;
      e -= n.dot(e) * n;
      error_m = e.norm();
      correction_ += settings_.track_gain * e;
      if (correction_.norm() > settings_.max_correction_m)
        correction_ *= settings_.max_correction_m / correction_.norm();
      const IkResult r =
          solver_->solve(waypoints_.back() + correction_, FootPoint::ball_centre, current);
      if (r.ok()) set_leg_angles(sent, leg_, r.angles_rad);
    }
    sent = skills::send_joints(t, model, sent, leg_joints(), settings_.max_speed_rad_s,
                               context().instance);
    const double held = t.time_in_state_s - segment_start_s_;
    if (held >= settings_.hold_s &&
        (error_m < 0.0005 || held >= settings_.hold_s + kMaxTrackingS)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "; tracking correction %.1f mm", correction_.norm() * 1e3);
      const std::string report = self_check(t, model, sent) + buf;
      const double measured_m = measured_error_m(model, t.tick.sensors.joint_rad);
      // Plus how far a re-location moved the mark: two looks at one mark that disagree mean one
      // was wrong, and it may be the one used (normally it moves the mark by under 1 mm).
      const double uncertainty_m = spread_m_ + settings_.mapper_floor_m + relocate_change_m_;
      char verdict[288];
      std::snprintf(
          verdict, sizeof verdict,
          "; measured %.1f mm + uncertainty %.1f mm (located frames' spread %.1f mm, mapper "
          "floor %.1f mm, re-location's change %.1f mm) %s tolerance %.1f mm",
          measured_m * 1e3, uncertainty_m * 1e3, spread_m_ * 1e3, settings_.mapper_floor_m * 1e3,
          relocate_change_m_ * 1e3,
          measured_m + uncertainty_m <= settings_.success_tolerance_m ? "within" : "exceeds the",
          settings_.success_tolerance_m * 1e3);
      if (measured_m + uncertainty_m > settings_.success_tolerance_m)
        return SkillResult::failed("missed", summary_ + report + verdict);
      return SkillResult::succeeded(summary_ + report + verdict);
    }
    return SkillResult::running();
  }

 protected:
  void on_configure(const ParamSet& p) override {
    (void)skills::robot_of(*this);
    settings_ = settings_schema().fill(p);
  }
  void on_activate() override {
    planned_ = false;
    segment_ = 0;
    segment_start_s_ = 0.0;
    correction_.setZero();
  }

 private:
  std::optional<SkillResult> plan(SkillTick& t, const RobotModel& model) {
    leg_ = t.blackboard.get(skills::key::kLeg);
    const std::string& solver_name = t.blackboard.get(skills::key::kSolver);
    solver_ = t.tick.stages.leg_solver(solver_name);
    if (solver_ == nullptr) {
      return SkillResult::failed("failed", "no reach instance '" + solver_name + "'");
    }
    target_then_ = t.blackboard.get(skills::key::kTarget);
    feet_then_ = t.blackboard.get(skills::key::kFeetAtLocate);
    spread_m_ = t.blackboard.get(skills::key::kTargetSpread);
    const double* change = t.blackboard.find(skills::key::kRelocateChange);
    relocate_change_m_ = change != nullptr ? *change : 0.0;
    const JointVector start = skills::commanded_joints(t);
    const Eigen::Vector3d target = reanchored_target(model, t.tick.sensors.joint_rad);
    const Eigen::Vector3d moved = target - target_then_;
    // The path locate_mark checked (its lift and press), from where the paw is now.
    skills::ReachPathRequest request = t.blackboard.get(skills::key::kPath);
    request.start_rad = leg_angles(start, leg_);
    // The floor as the measured joints put it, as locate_mark's check had it: under load the
    // servos sag, and the commanded posture's floor is tilted from the real one by enough to
    // put a mark the check reached at the edge of the leg's reach out of it.
    request.floor_normal = skills::standing_floor_normal(model, t.tick.sensors.joint_rad, leg_);
    request.target_m = target;
    request.ball_radius_m = model.ball_radius_m();
    const skills::ReachPath path = skills::plan_reach_path(*solver_, request);
    if (!path.ok()) return SkillResult::failed("unreachable", path.failure);
    start_ball_ = path.start_ball_m;
    waypoints_ = path.waypoints_m;
    durations_.clear();
    LegAngles branch = leg_angles(start, leg_);
    for (const LegAngles& w : path.angles_rad) {
      JointVector a = start, b = start;
      set_leg_angles(a, leg_, branch);
      set_leg_angles(b, leg_, w);
      // Straight lines in space are not straight in joint space: 1.3× margin for the bend.
      durations_.push_back(
          1.3 * motion_duration_s(model, a, b, leg_joints(), settings_.max_speed_rad_s, 0.3));
      branch = w;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%s on (%.3f, %.3f) m (re-anchored by %.1f mm to the standing feet)",
                  std::string(leg_name(leg_)).c_str(), target.x(), target.y(), moved.norm() * 1e3);
    summary_ = buf;
    return std::nullopt;
  }

  /// The located mark moved with the three standing feet (which stay put on the floor): where
  /// the mark is now in the body frame, from the measured joints.
  Eigen::Vector3d reanchored_target(const RobotModel& model, const JointVector& measured) const {
    return skills::reanchor_to_standing_feet(target_then_, feet_then_,
                                             skills::paw_contacts(model, measured), leg_);
  }

  /// The measured contact point (joint encoders) to the re-anchored mark, along the floor.
  double measured_error_m(const RobotModel& model, const JointVector& measured) const {
    const Eigen::Vector3d n = skills::standing_floor_normal(model, measured, leg_);
    const Eigen::Vector3d contact =
        model.foot_point(leg_, leg_angles(measured, leg_), FootPoint::ball_centre) -
        model.ball_radius_m() * n;
    Eigen::Vector3d e = reanchored_target(model, measured) - contact;
    e -= n.dot(e) * n;
    return e.norm();
  }

  /// What the robot itself measures at the end (joint encoders): the paw's contact point to the
  /// re-anchored mark, and the paw to where it was commanded, both along the floor.
  std::string self_check(const SkillTick& t, const RobotModel& model,
                         const JointVector& commanded) const {
    const JointVector& measured = t.tick.sensors.joint_rad;
    const Eigen::Vector3d n = skills::standing_floor_normal(model, measured, leg_);
    const auto along_floor = [&](const Eigen::Vector3d& v) { return (v - n.dot(v) * n).norm(); };
    const Eigen::Vector3d ball =
        model.foot_point(leg_, leg_angles(measured, leg_), FootPoint::ball_centre);
    const Eigen::Vector3d ball_commanded =
        model.foot_point(leg_, leg_angles(commanded, leg_), FootPoint::ball_centre);
    const Eigen::Vector3d contact = ball - model.ball_radius_m() * n;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "; measured: contact %.1f mm from the re-anchored mark, paw %.1f mm from its "
                  "command",
                  along_floor(contact - reanchored_target(model, measured)) * 1e3,
                  along_floor(ball - ball_commanded) * 1e3);
    return buf;
  }

  /// The tracking correction stops after hold_s plus this even if not within 0.5 mm.
  static constexpr double kMaxTrackingS = 2.0;
  ReachPawSettings settings_;
  Eigen::Vector3d correction_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_then_ = Eigen::Vector3d::Zero();
  double spread_m_ = 0.0;  ///< the located frames' spread (blackboard mark.target_spread_m)
  double relocate_change_m_ = 0.0;  ///< mark.relocate_change_m (0 if not re-located)
  std::array<Eigen::Vector3d, 4> feet_then_;
  bool planned_ = false;
  Leg leg_ = Leg::LF;
  const LegSolver* solver_ = nullptr;
  Eigen::Vector3d start_ball_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> waypoints_;
  std::vector<double> durations_;
  std::size_t segment_ = 0;
  double segment_start_s_ = 0.0;
  std::string summary_;
};

}  // namespace
}  // namespace pawprint::reach_paw

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::reach_paw::ReachPaw, "reach_paw");
