// SPDX-License-Identifier: Apache-2.0
// Smooth, speed-limited joint motion for skills: a point-to-point joint trajectory with a cubic
// ease-in/ease-out profile whose duration keeps every joint under its speed limit, and a per-tick
// rate limiter that guarantees the limit whatever produced the next target.
#pragma once

#include <array>

#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {

/// Which joints a motion moves (the others are left alone).
using JointMask = std::array<bool, kJointCount>;
JointMask head_and_leg_joints();
JointMask leg_joints();
JointMask head_joints();

/// 3x² − 2x³ on [0, 1] (clamped outside): zero speed at both ends, peak slope 1.5.
double smoothstep(double x);

/// The fastest `joint` may move: its description limit, capped by `speed_cap_rad_s` if > 0.
double joint_speed_limit(const RobotModel& model, JointId joint, double speed_cap_rad_s);

/// The shortest smoothstep duration that moves every masked joint from `from` to `to` within
/// joint_speed_limit (the profile's peak speed is 1.5× the mean), and at least `min_duration_s`.
double motion_duration_s(const RobotModel& model, const JointVector& from, const JointVector& to,
                         const JointMask& mask, double speed_cap_rad_s, double min_duration_s);

/// Point-to-point joint motion: at(t) = from + smoothstep(t / T)·(to − from) on masked joints.
class JointTrajectory {
 public:
  JointTrajectory() = default;
  JointTrajectory(const RobotModel& model, const JointVector& from, const JointVector& to,
                  const JointMask& mask, double speed_cap_rad_s, double min_duration_s = 0.1);
  JointVector at(double t_s) const;
  double duration_s() const { return duration_s_; }
  bool done(double t_s) const { return t_s >= duration_s_; }
  const JointVector& goal() const { return to_; }

 private:
  JointVector from_{};
  JointVector to_{};
  JointMask mask_{};
  double duration_s_ = 0.0;
};

/// `next` with each masked joint's step from `previous` clamped to joint_speed_limit · dt and
/// then to the joint limits. The last line of defence: what a skill commands never moves a joint
/// faster than its limit, even if a planner's target jumps.
JointVector limit_rate(const RobotModel& model, const JointVector& previous,
                       const JointVector& next, const JointMask& mask, double dt_s,
                       double speed_cap_rad_s);

}  // namespace pawprint
