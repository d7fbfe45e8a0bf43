// SPDX-License-Identifier: Apache-2.0
// go_to_posture: a smooth joint trajectory (cubic ease-in/out, kinematics/motion.hpp) from the
// commanded joints to a named posture of the robot description, optionally with other head
// angles and leg angles (left and right take the same values: on the ERS-7 a positive angle
// means "away from the body" on both sides); no joint faster than min(its limit, max_speed_rad_s).
// Succeeds after holding settle_s.
//
// transition: planted (default) keeps every planted foot where it stands on the floor: if the
// joint interpolation would slide a foot more than slide_tolerance_m, the move is planned by
// plan_posture_transition (skills/posture_transition.hpp: the front paws stay put, every foot
// whose place changes by more than that takes a step — weight shift, lift, carry, place, shift
// back — and the body then moves to the target pose with all feet planted, every leg solved with
// the exact IK each tick). transition: joints interpolates the joints as before. Either way the
// feet that the joint interpolation would slide are reported (outcome reason and a log line).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/posture_transition.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint::go_to_posture {
namespace {

spdlog::logger& logger() {
  static std::shared_ptr<spdlog::logger> instance = [] {
    if (auto existing = spdlog::get("go_to_posture")) return existing;
    return spdlog::stderr_color_mt("go_to_posture");
  }();
  return *instance;
}

enum class Transition { planted, joints };

struct GoToPostureSettings {
  std::string posture;  ///< empty: the description's default posture
  std::vector<double> head_rad;
  std::vector<double> front_leg_rad;
  std::vector<double> hind_leg_rad;
  double max_speed_rad_s = 1.0;
  double settle_s = 0.3;
  Transition transition = Transition::planted;
  double slide_tolerance_m = 0.003;
  double step_lift_m = 0.02;
  double margin_m = 0.015;
  double max_lower_m = 0.04;
  double track_gain = 0.1;
  double max_correction_m = 0.006;
};

class GoToPosture final : public Skill {
 public:
  static SettingsSchema<GoToPostureSettings> settings_schema() {
    using S = GoToPostureSettings;
    SettingsSchema<S> s;
    s.string("posture", &S::posture,
             "a posture of the robot description (empty: its default posture)");
    s.numbers("head_rad", &S::head_rad,
              "head tilt, pan, nod instead of the posture's (empty: the posture's)")
        .range(-1.6, 1.6);
    s.numbers("front_leg_rad", &S::front_leg_rad,
              "front legs j1, j2, j3, both sides (empty: the posture's)")
        .range(-2.3, 2.3);
    s.numbers("hind_leg_rad", &S::hind_leg_rad,
              "hind legs j1, j2, j3, both sides (empty: the posture's)")
        .range(-2.3, 2.3);
    s.number("max_speed_rad_s", &S::max_speed_rad_s,
             "fastest any joint moves (also capped by its limit)")
        .range(0.01, 10.0);
    s.number("settle_s", &S::settle_s, "hold the posture this long before succeeding")
        .range(0.0, 60.0);
    s.choice("transition", &S::transition,
             {{"planted", Transition::planted}, {"joints", Transition::joints}},
             "planted: no planted foot slides on the floor (front paws stay put; a foot whose "
             "place changes by more than slide_tolerance_m steps: weight shift, lift, carry, "
             "place; then the body moves with all feet planted, exact IK every tick); joints: "
             "interpolate the joint angles (feet may slide; they are reported). Planted falls back "
             "to joints, saying why, when no planted plan exists (e.g. from a deep crouch to the "
             "straight-legged stand)");
    s.number("slide_tolerance_m", &S::slide_tolerance_m,
             "a foot that would move less than this over the floor stays planted (planted), or "
             "is not reported (joints)")
        .range(0.0, 0.05);
    s.number("step_lift_m", &S::step_lift_m,
             "planted: how high a stepping foot's ball is lifted (lowered to 10 mm if the limits "
             "need it)")
        .range(0.01, 0.06);
    s.number("margin_m", &S::margin_m,
             "planted: centre-of-mass margin inside the other three feet while a foot steps")
        .range(0.0, 0.1);
    s.number("max_lower_m", &S::max_lower_m,
             "planted: how far the weight shift may lower the body if the legs are too straight")
        .range(0.0, 0.1);
    s.number("track_gain", &S::track_gain,
             "planted: per-tick gain of the correction that moves each foot's commanded ball "
             "centre until the measured one (joint encoders) is where the plan has it (servo "
             "sag would splay the feet); 0: off")
        .range(0.0, 1.0);
    s.number("max_correction_m", &S::max_correction_m, "planted: largest such correction")
        .range(0.0, 0.02);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "move smoothly (speed-limited) to a posture of the robot description and head angles, "
           "stepping feet whose place changes instead of dragging them (transition: planted); "
           "reports the feet a joint interpolation would slide; outcome: succeeded";
  }
  static SkillPorts ports() {
    return SkillPorts()
        .may_read(skills::key::kCommanded,
                  "starts from the joints last commanded (the measured ones if none was)")
        .writes(skills::key::kCommanded, "the joints it commands, every tick");
  }

  SkillResult tick(SkillTick& t) override {
    const RobotModel& model = skills::robot_of(*this);
    if (!planned_) {
      plan(t, model);
      planned_ = true;
    }
    return plan_ ? tick_planted(t, model) : tick_joints(t, model);
  }

 private:
  void plan(SkillTick& t, const RobotModel& model) {
    const std::string& posture = settings_.posture;
    JointVector goal =
        model.posture(posture.empty() ? model.description().default_posture : posture);
    if (head_) set_head_angles(goal, *head_);
    for (Leg leg : kAllLegs) {
      const auto& legs = is_front(leg) ? front_ : hind_;
      if (legs) set_leg_angles(goal, leg, *legs);
    }
    const JointVector start = skills::commanded_joints(t);
    const double tol = settings_.slide_tolerance_m;
    const std::string sliding =
        skills::describe_slides(skills::joint_path_slides(model, start, goal), tol);
    char tol_mm[32];
    std::snprintf(tol_mm, sizeof tol_mm, "%.1f mm", tol * 1e3);
    const std::string slide_report =
        sliding.empty()
            ? std::string("no foot would slide more than ") + tol_mm + " along the joint path"
            : std::string("feet that slide more than ") + tol_mm +
                  " on the floor along the joint path: " + sliding;
    plan_.reset();
    summary_ = slide_report;
    if (settings_.transition == Transition::planted && !sliding.empty()) {
      skills::TransitionOptions o;
      o.planted_tolerance_m = tol;
      o.margin_m = settings_.margin_m;
      o.max_lower_m = settings_.max_lower_m;
      o.lift_m = settings_.step_lift_m;
      o.min_lift_m = std::min(0.01, o.lift_m);
      skills::PostureTransition p = skills::plan_posture_transition(model, start, goal, o);
      if (p.ok()) {
        plan_ = std::move(p);
        summary_ = "planted transition: " + plan_->summary() +
                   "; joint interpolation would have slid " + sliding;
        phase_durations_.clear();
        for (const skills::TransitionPhase& ph : plan_->phases) {
          // Straight lines in space are not straight in joint space: 1.3× margin for the bend.
          phase_durations_.push_back(1.3 * motion_duration_s(model, ph.joints_from, ph.joints_to,
                                                             leg_joints(),
                                                             settings_.max_speed_rad_s, 0.3));
        }
        phase_ = 0;
        phase_start_s_ = 0.0;
        ideal_ = ideal_previous_ = start;
        for (auto& c : correction_) c.setZero();
        head_trajectory_ =
            JointTrajectory(model, start, goal, head_joints(), settings_.max_speed_rad_s);
        logger().info("{}: {}", context().instance, summary_);
        return;
      }
      summary_ = "planted transition impossible (" + p.failure + "), moved the joints instead; " +
                 slide_report;
    }
    if (!sliding.empty()) logger().warn("{}: {}", context().instance, summary_);
    trajectory_ =
        JointTrajectory(model, start, goal, head_and_leg_joints(), settings_.max_speed_rad_s);
  }

  SkillResult tick_joints(SkillTick& t, const RobotModel& model) {
    const JointVector sent =
        skills::send_joints(t, model, trajectory_.at(t.time_in_state_s), head_and_leg_joints(),
                            settings_.max_speed_rad_s, context().instance);
    const double end = trajectory_.duration_s() + settings_.settle_s;
    bool there = true;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (head_and_leg_joints()[i])
        there = there && std::fabs(sent[i] - trajectory_.goal()[i]) < 1e-9;
    }
    return there && t.time_in_state_s >= end ? SkillResult::succeeded(summary_)
                                             : SkillResult::running();
  }

  SkillResult tick_planted(SkillTick& t, const RobotModel& model) {
    const double now = t.time_in_state_s;
    JointVector q = skills::commanded_joints(t);
    const JointVector head = head_trajectory_.at(now);
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (head_joints()[i]) q[i] = head[i];
    }
    const auto& phases = plan_->phases;
    double s = 1.0;
    if (phase_ < phases.size()) {
      // A foot leaves the floor only once the head (part of the centre of mass the weight shift
      // was planned with) is where the plan has it.
      if (!phases[phase_].moves_body && !head_trajectory_.done(now)) phase_start_s_ = now;
      s = smoothstep((now - phase_start_s_) / phase_durations_[phase_]);
      ideal_ = plan_->joints_at(model, phase_, s, ideal_);
    }
    track(t, model);
    for (Leg leg : kAllLegs) {
      const auto i = static_cast<std::size_t>(leg);
      const Eigen::Vector3d ball =
          model.foot_point(leg, leg_angles(ideal_, leg), FootPoint::ball_centre);
      const IkResult r = model.solve_leg(leg, ball + correction_[i], FootPoint::ball_centre,
                                         leg_angles(ideal_, leg));
      set_leg_angles(q, leg, r.ok() ? r.angles_rad : leg_angles(ideal_, leg));
    }
    const JointVector sent = skills::send_joints(t, model, q, head_and_leg_joints(),
                                                 settings_.max_speed_rad_s, context().instance);
    double off = 0.0;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (head_and_leg_joints()[i]) off = std::max(off, std::fabs(sent[i] - q[i]));
    }
    if (phase_ < phases.size()) {
      if (s >= 1.0 && off < 1e-6) {
        ++phase_;
        phase_start_s_ = now;
        if (phase_ == phases.size()) done_s_ = now;
      }
      return SkillResult::running();
    }
    return off < 1e-6 &&
                   now >= std::max(done_s_, head_trajectory_.duration_s()) + settings_.settle_s
               ? SkillResult::succeeded(summary_ + correction_report())
               : SkillResult::running();
  }

  /// The loaded servos sag (a few hundredths of a radian), which would splay the planted feet and
  /// make them slip: each foot's commanded ball centre is corrected (integrally, bounded) until
  /// the measured one, from the joint encoders, is where the plan has it.
  void track(const SkillTick& t, const RobotModel& model) {
    if (settings_.track_gain <= 0.0) return;
    const JointVector& measured = t.tick.sensors.joint_rad;
    for (Leg leg : kAllLegs) {
      const auto i = static_cast<std::size_t>(leg);
      const Eigen::Vector3d planned =
          model.foot_point(leg, leg_angles(ideal_previous_, leg), FootPoint::ball_centre);
      const Eigen::Vector3d actual =
          model.foot_point(leg, leg_angles(measured, leg), FootPoint::ball_centre);
      correction_[i] += settings_.track_gain * (planned - actual);
      const double n = correction_[i].norm();
      if (n > settings_.max_correction_m) correction_[i] *= settings_.max_correction_m / n;
    }
    ideal_previous_ = ideal_;
  }

  std::string correction_report() const {
    double worst = 0.0;
    for (const auto& c : correction_) worst = std::max(worst, c.norm());
    char buf[96];
    std::snprintf(buf, sizeof buf, "; sag correction up to %.1f mm per foot", worst * 1e3);
    return buf;
  }

 protected:
  void on_configure(const ParamSet& p) override {
    const RobotModel& model = skills::robot_of(*this);
    settings_ = settings_schema().fill(p);
    const std::string& posture = settings_.posture;
    if (!posture.empty()) (void)model.posture(posture);  // throws naming the known postures
    const auto& head = settings_.head_rad;
    if (head.size() == 3) {
      head_ = HeadAngles{head[0], head[1], head[2]};
    } else if (!head.empty()) {
      throw PluginError("go_to_posture: head_rad needs 3 values (tilt, pan, nod) or none");
    }
    front_ = leg_angles_of(settings_.front_leg_rad, "front_leg_rad");
    hind_ = leg_angles_of(settings_.hind_leg_rad, "hind_leg_rad");
  }
  void on_activate() override {
    planned_ = false;
    plan_.reset();
  }

 private:
  static std::optional<LegAngles> leg_angles_of(const std::vector<double>& v,
                                                const std::string& key) {
    if (v.empty()) return std::nullopt;
    if (v.size() != 3) throw PluginError("go_to_posture: " + key + " needs 3 values or none");
    return LegAngles(v[0], v[1], v[2]);
  }
  GoToPostureSettings settings_;
  std::optional<LegAngles> front_, hind_;
  std::optional<HeadAngles> head_;
  bool planned_ = false;
  std::string summary_;
  JointTrajectory trajectory_;  ///< joints mode (or when no foot would slide)
  // Planted mode.
  std::optional<skills::PostureTransition> plan_;
  std::vector<double> phase_durations_;
  std::size_t phase_ = 0;
  double phase_start_s_ = 0.0;
  double done_s_ = 0.0;
  JointVector ideal_{};           ///< the plan's joints now (before the sag correction)
  JointVector ideal_previous_{};  ///< last tick's, which the measured joints answer
  std::array<Eigen::Vector3d, 4> correction_;
  JointTrajectory head_trajectory_;
};

}  // namespace
}  // namespace pawprint::go_to_posture

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::go_to_posture::GoToPosture, "go_to_posture");
