// SPDX-License-Identifier: Apache-2.0
// shift_weight: before the paw in `reach.leg` leaves the floor, moves the body (by moving all
// four feet in the body frame, so none of them slides) until the centre of mass lies inside the
// triangle of the other three feet by `margin_m`. The shift comes from the kinematics'
// shift_for_lift on the measured joints, as locate_mark's paw decision predicted it: the servos
// sag under load, so the real centre of mass and feet are the measured ones, and a shift planned
// on the commanded joints (1–1.5 mm longer in the eval) moves the shoulder farther from a mark
// than the decision allowed for. It is applied to the commanded feet. The path is a straight body
// translation, eased in and out, every foot solved with the exact IK each tick, and rate-limited.
// Outcomes: succeeded, unbalanced (no such shift).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/kinematics/balance.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint::shift_weight {
namespace {

struct ShiftWeightSettings {
  double margin_m = 0.015;
  double max_lower_m = 0.04;
  double max_speed_rad_s = 0.6;
  double settle_s = 0.4;
};

class ShiftWeight final : public Skill {
 public:
  static SettingsSchema<ShiftWeightSettings> settings_schema() {
    using S = ShiftWeightSettings;
    SettingsSchema<S> s;
    s.number("margin_m", &S::margin_m, "centre-of-mass margin inside the three-foot triangle")
        .range(0.0, 0.1);
    s.number("max_lower_m", &S::max_lower_m,
             "how far the body may come down if the legs are too straight")
        .range(0.0, 0.1);
    s.number("max_speed_rad_s", &S::max_speed_rad_s, "fastest any leg joint moves")
        .range(0.01, 10.0);
    s.number("settle_s", &S::settle_s, "hold the shifted stance this long before succeeding")
        .range(0.0, 60.0);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "shift the body over the three feet that stay down so the centre of mass is inside "
           "their triangle with a margin; outcomes: succeeded, unbalanced";
  }
  static SkillPorts ports() {
    return SkillPorts()
        .reads(skills::key::kLeg, "the paw to be lifted")
        .writes(skills::key::kShift, "the planned body shift (body axes)")
        .writes(skills::key::kMargin, "the planned centre-of-mass margin after the shift")
        .may_read(skills::key::kCommanded,
                  "starts from the joints last commanded (the measured ones if none was)")
        .writes(skills::key::kCommanded, "the joints it commands, every tick");
  }

  SkillResult tick(SkillTick& t) override {
    const RobotModel& model = skills::robot_of(*this);
    if (!planned_) {
      const Leg leg = t.blackboard.get(skills::key::kLeg);
      start_ = skills::commanded_joints(t);
      const LiftShift plan = shift_for_lift(model, t.tick.sensors.joint_rad, leg,
                                            settings_.margin_m, settings_.max_lower_m);
      if (!plan.ok()) {
        return SkillResult::failed(
            "unbalanced", std::string(leg_name(leg)) + " cannot be lifted: " + plan.reason);
      }
      shift_ = plan.shift_m;
      for (Leg l : kAllLegs) {
        ball_start_[static_cast<std::size_t>(l)] =
            model.foot_point(l, leg_angles(start_, l), FootPoint::ball_centre);
      }
      const JointVector goal = pose_at(model, 1.0, start_);
      duration_s_ =
          motion_duration_s(model, start_, goal, leg_joints(), settings_.max_speed_rad_s, 0.3);
      t.blackboard.set(skills::key::kShift, shift_);
      t.blackboard.set(skills::key::kMargin, plan.margin_after_m);
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "shift %.1f mm (lowered %.1f mm), margin %.1f → %.1f mm for lifting %s",
                    shift_.norm() * 1e3, plan.lowered_m * 1e3, plan.margin_before_m * 1e3,
                    plan.margin_after_m * 1e3, std::string(leg_name(leg)).c_str());
      summary_ = buf;
      planned_ = true;
    }
    const double s = smoothstep(t.time_in_state_s / duration_s_);
    const JointVector q = pose_at(model, s, skills::commanded_joints(t));
    const JointVector sent = skills::send_joints(t, model, q, leg_joints(),
                                                 settings_.max_speed_rad_s, context().instance);
    const JointVector goal = pose_at(model, 1.0, sent);
    double off = 0.0;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (leg_joints()[i]) off = std::max(off, std::fabs(goal[i] - sent[i]));
    }
    if (t.time_in_state_s >= duration_s_ + settings_.settle_s && off < 1e-6)
      return SkillResult::succeeded(summary_);
    return SkillResult::running();
  }

 protected:
  void on_configure(const ParamSet& p) override {
    (void)skills::robot_of(*this);
    settings_ = settings_schema().fill(p);
  }
  void on_activate() override { planned_ = false; }

 private:
  /// Every foot at its start position minus `s`·shift (the body moved by s·shift); `branch`
  /// picks the IK branch. A foot the IK cannot place keeps its start angles.
  JointVector pose_at(const RobotModel& model, double s, const JointVector& branch) const {
    JointVector q = start_;
    for (Leg l : kAllLegs) {
      const auto i = static_cast<std::size_t>(l);
      const IkResult r = model.solve_leg(l, ball_start_[i] - s * shift_, FootPoint::ball_centre,
                                         leg_angles(branch, l));
      if (r.ok()) set_leg_angles(q, l, r.angles_rad);
    }
    return q;
  }

  ShiftWeightSettings settings_;
  bool planned_ = false;
  JointVector start_{};
  std::array<Eigen::Vector3d, 4> ball_start_;
  Eigen::Vector3d shift_ = Eigen::Vector3d::Zero();
  double duration_s_ = 1.0;
  std::string summary_;
};

}  // namespace
}  // namespace pawprint::shift_weight

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::shift_weight::ShiftWeight, "shift_weight");
