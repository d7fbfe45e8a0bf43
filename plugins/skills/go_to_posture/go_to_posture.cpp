// SPDX-License-Identifier: Apache-2.0
// go_to_posture: a smooth joint trajectory (cubic ease-in/out, kinematics/motion.hpp) from the
// commanded joints to a named posture of the robot description, optionally with other head
// angles and leg angles (left and right take the same values: on the ERS-7 a positive angle
// means "away from the body" on both sides); no joint faster than min(its limit, max_speed_rad_s).
// Succeeds after holding settle_s.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint::go_to_posture {
namespace {

struct GoToPostureSettings {
  std::string posture;  ///< empty: the description's default posture
  std::vector<double> head_rad;
  std::vector<double> front_leg_rad;
  std::vector<double> hind_leg_rad;
  double max_speed_rad_s = 1.0;
  double settle_s = 0.3;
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
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "move smoothly (speed-limited) to a posture of the robot description and head angles; "
           "outcome: succeeded";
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
      const std::string& posture = settings_.posture;
      JointVector goal =
          model.posture(posture.empty() ? model.description().default_posture : posture);
      if (head_) set_head_angles(goal, *head_);
      for (Leg leg : kAllLegs) {
        const auto& legs = is_front(leg) ? front_ : hind_;
        if (legs) set_leg_angles(goal, leg, *legs);
      }
      trajectory_ = JointTrajectory(model, skills::commanded_joints(t), goal, head_and_leg_joints(),
                                    settings_.max_speed_rad_s);
      planned_ = true;
    }
    const JointVector sent =
        skills::send_joints(t, model, trajectory_.at(t.time_in_state_s), head_and_leg_joints(),
                            settings_.max_speed_rad_s, context().instance);
    const double end = trajectory_.duration_s() + settings_.settle_s;
    bool there = true;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (head_and_leg_joints()[i])
        there = there && std::fabs(sent[i] - trajectory_.goal()[i]) < 1e-9;
    }
    return there && t.time_in_state_s >= end ? SkillResult::succeeded() : SkillResult::running();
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
  void on_activate() override { planned_ = false; }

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
  JointTrajectory trajectory_;
};

}  // namespace
}  // namespace pawprint::go_to_posture

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::go_to_posture::GoToPosture, "go_to_posture");
