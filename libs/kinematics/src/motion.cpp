// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/motion.hpp"

#include <algorithm>
#include <cmath>

namespace pawprint {

namespace {
bool is_head(JointId j) {
  return j == JointId::head_tilt || j == JointId::head_pan || j == JointId::head_nod;
}
bool is_leg(JointId j) {
  return index_of(j) >= index_of(JointId::lf_j1) && index_of(j) <= index_of(JointId::rh_j3);
}
}  // namespace

JointMask head_and_leg_joints() {
  JointMask m{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto j = static_cast<JointId>(i);
    m[i] = is_head(j) || is_leg(j);
  }
  return m;
}
JointMask leg_joints() {
  JointMask m{};
  for (std::size_t i = 0; i < kJointCount; ++i) m[i] = is_leg(static_cast<JointId>(i));
  return m;
}
JointMask head_joints() {
  JointMask m{};
  for (std::size_t i = 0; i < kJointCount; ++i) m[i] = is_head(static_cast<JointId>(i));
  return m;
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

double joint_speed_limit(const RobotModel& model, JointId joint, double speed_cap_rad_s) {
  const double limit = model.max_speed_rad_s(joint);
  return speed_cap_rad_s > 0.0 ? std::min(limit, speed_cap_rad_s) : limit;
}

double motion_duration_s(const RobotModel& model, const JointVector& from, const JointVector& to,
                         const JointMask& mask, double speed_cap_rad_s, double min_duration_s) {
  double t = min_duration_s;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!mask[i]) continue;
    const double v = joint_speed_limit(model, static_cast<JointId>(i), speed_cap_rad_s);
    if (v > 0.0) t = std::max(t, 1.5 * std::fabs(to[i] - from[i]) / v);
  }
  return t;
}

JointTrajectory::JointTrajectory(const RobotModel& model, const JointVector& from,
                                 const JointVector& to, const JointMask& mask,
                                 double speed_cap_rad_s, double min_duration_s)
    : from_(from), to_(to), mask_(mask) {
  to_ = from_;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (mask_[i]) to_[i] = model.limits(static_cast<JointId>(i)).clamp(to[i]);
  }
  duration_s_ = motion_duration_s(model, from_, to_, mask_, speed_cap_rad_s, min_duration_s);
}

JointVector JointTrajectory::at(double t_s) const {
  const double s = duration_s_ > 0.0 ? smoothstep(t_s / duration_s_) : 1.0;
  JointVector q = from_;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (mask_[i]) q[i] = from_[i] + s * (to_[i] - from_[i]);
  }
  return q;
}

JointVector limit_rate(const RobotModel& model, const JointVector& previous,
                       const JointVector& next, const JointMask& mask, double dt_s,
                       double speed_cap_rad_s) {
  JointVector q = previous;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!mask[i]) continue;
    const auto j = static_cast<JointId>(i);
    const double step = joint_speed_limit(model, j, speed_cap_rad_s) * dt_s;
    q[i] = model.limits(j).clamp(previous[i] + std::clamp(next[i] - previous[i], -step, step));
  }
  return q;
}

}  // namespace pawprint
