// SPDX-License-Identifier: Apache-2.0
// hold_posture: moves the head and legs from where they are to a fixed posture, no joint faster
// than max_speed_rad_s, then holds it. The simplest real behaviour, and the "initialise" step of
// larger ones. Left and right legs take the same values: on the ERS-7 a positive angle means
// "away from the body" on both sides, so equal values give a mirror-symmetric pose.
#include <algorithm>
#include <cmath>

#include "pawprint/runtime/registry.hpp"

namespace pawprint {
namespace {

class HoldPosture final : public Behavior {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.numbers("head_rad", {0.0, 0.0, 0.0}, "head tilt, pan, nod to hold").size(3).range(-1.6, 1.6);
    s.numbers("front_leg_rad", {0.0, 0.0, 0.5236}, "front legs j1, j2, j3 (both sides)")
        .size(3)
        .range(-2.3, 2.3);
    s.numbers("hind_leg_rad", {0.0, 0.0, 0.5236}, "hind legs j1, j2, j3 (both sides)")
        .size(3)
        .range(-2.3, 2.3);
    s.number("max_speed_rad_s", 1.0, "fastest any joint moves on the way").range(0.01, 10.0);
    s.number("hold_s", 0.0, "succeed after holding this long once there (0: hold forever)")
        .range(0.0, 1e6);
    return s;
  }
  static const char* description() {
    return "move smoothly (speed-limited) to a fixed head and leg posture and hold it";
  }

  BehaviorStatus tick(TickContext& ctx) override {
    if (!started_) {
      current_ = ctx.sensors.joint_rad;  // start from where the robot really is
      started_ = true;
    }
    const double step = max_speed_ * ctx.period_s;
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
    if (hold_s_ > 0.0 && ctx.time_s - *arrived_at_ >= hold_s_) return BehaviorStatus::succeeded;
    return BehaviorStatus::running;
  }

 protected:
  void on_configure(const ParamSet& p) override {
    const auto& head = p.get_numbers("head_rad");
    const auto& front = p.get_numbers("front_leg_rad");
    const auto& hind = p.get_numbers("hind_leg_rad");
    target_[index_of(JointId::head_tilt)] = head[0];
    target_[index_of(JointId::head_pan)] = head[1];
    target_[index_of(JointId::head_nod)] = head[2];
    for (Leg leg : kAllLegs) {
      const auto& values = is_front(leg) ? front : hind;
      for (int j = 0; j < 3; ++j) target_[index_of(leg_joint(leg, j))] = values[j];
    }
    max_speed_ = p.get_number("max_speed_rad_s");
    hold_s_ = p.get_number("hold_s");
  }

 private:
  std::array<std::optional<double>, kJointCount> target_{};
  JointVector current_{};
  double max_speed_ = 1.0;
  double hold_s_ = 0.0;
  bool started_ = false;
  std::optional<double> arrived_at_;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::HoldPosture, "hold_posture");
