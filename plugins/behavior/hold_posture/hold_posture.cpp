// SPDX-License-Identifier: Apache-2.0
// hold_posture: moves the head and legs from where they are to a fixed posture, no joint faster
// than max_speed_rad_s, then holds it. The simplest real behaviour, and the "initialise" step of
// larger ones. Left and right legs take the same values: on the ERS-7 a positive angle means
// "away from the body" on both sides, so equal values give a mirror-symmetric pose.
#include <algorithm>
#include <cmath>
#include <vector>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::hold_posture {
namespace {

struct HoldPostureSettings {
  std::vector<double> head_rad{0.0, 0.0, 0.0};
  std::vector<double> front_leg_rad{0.0, 0.0, 0.5236};
  std::vector<double> hind_leg_rad{0.0, 0.0, 0.5236};
  double max_speed_rad_s = 1.0;
  double hold_s = 0.0;
};

class HoldPosture final : public Behavior {
 public:
  static SettingsSchema<HoldPostureSettings> settings_schema() {
    using S = HoldPostureSettings;
    SettingsSchema<S> s;
    s.numbers("head_rad", &S::head_rad, "head tilt, pan, nod to hold").size(3).range(-1.6, 1.6);
    s.numbers("front_leg_rad", &S::front_leg_rad, "front legs j1, j2, j3 (both sides)")
        .size(3)
        .range(-2.3, 2.3);
    s.numbers("hind_leg_rad", &S::hind_leg_rad, "hind legs j1, j2, j3 (both sides)")
        .size(3)
        .range(-2.3, 2.3);
    s.number("max_speed_rad_s", &S::max_speed_rad_s, "fastest any joint moves on the way")
        .range(0.01, 10.0);
    s.number("hold_s", &S::hold_s, "succeed after holding this long once there (0: hold forever)")
        .range(0.0, 1e6);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "move smoothly (speed-limited) to a fixed head and leg posture and hold it";
  }

  BehaviorStatus tick(TickContext& ctx) override {
    if (!started_) {
      current_ = ctx.sensors.joint_rad;  // start from where the robot really is
      started_ = true;
    }
    const double step = settings_.max_speed_rad_s * ctx.period_s;
    bool there = true;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (!target_[i]) continue;
      const double delta = std::clamp(*target_[i] - current_[i], -step, step);
      current_[i] += delta;
      there = there && std::fabs(*target_[i] - current_[i]) < 1e-9;
      ctx.command.set(static_cast<JointId>(i), current_[i], context().instance);
    }
    if (!there) return BehaviorStatus::running;
    if (!arrived_at_) arrived_at_ = ctx.time_s;
    if (settings_.hold_s > 0.0 && ctx.time_s - *arrived_at_ >= settings_.hold_s)
      return BehaviorStatus::succeeded;
    return BehaviorStatus::running;
  }

 protected:
  void on_configure(const ParamSet& p) override {
    settings_ = settings_schema().fill(p);
    const auto& head = settings_.head_rad;
    const auto& front = settings_.front_leg_rad;
    const auto& hind = settings_.hind_leg_rad;
    target_[index_of(JointId::head_tilt)] = head[0];
    target_[index_of(JointId::head_pan)] = head[1];
    target_[index_of(JointId::head_nod)] = head[2];
    for (Leg leg : kAllLegs) {
      const auto& values = is_front(leg) ? front : hind;
      for (int j = 0; j < 3; ++j) target_[index_of(leg_joint(leg, j))] = values[j];
    }
  }

 private:
  std::array<std::optional<double>, kJointCount> target_{};
  JointVector current_{};
  HoldPostureSettings settings_;
  bool started_ = false;
  std::optional<double> arrived_at_;
};

}  // namespace
}  // namespace pawprint::hold_posture

PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::hold_posture::HoldPosture, "hold_posture");
