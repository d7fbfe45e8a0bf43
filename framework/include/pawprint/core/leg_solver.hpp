// SPDX-License-Identifier: Apache-2.0
// Reach stage: a foot target in the body frame → one leg's joint angles, with a status.
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "pawprint/core/plugin.hpp"
#include "pawprint/core/types.hpp"

namespace pawprint {

enum class IkStatus {
  ok,
  out_of_reach,  ///< no joint angles put the foot point there
  joint_limit,   ///< solutions exist but every one violates a joint limit
};
std::string_view ik_status_name(IkStatus status);

/// Which point of the foot a target refers to.
enum class FootPoint {
  ball_centre,  ///< centre of the ball of the foot
  contact,      ///< ball centre minus the ball radius along the body z axis (floor normal)
};

struct IkResult {
  IkStatus status = IkStatus::out_of_reach;
  /// When ok: the solution (within the joint limits). Otherwise the `current` angles passed in
  /// (clamped to the limits), so a caller that ignores the status still commands nothing unsafe.
  LegAngles angles_rad = LegAngles::Zero();
  double residual_m = 0.0;  ///< |FK(angles) − target| for ok; distance to reach otherwise
  bool ok() const { return status == IkStatus::ok; }
};

class LegSolver : public Plugin {
 public:
  static constexpr const char* kStage = "reach";
  /// The leg this instance solves for (set by its parameters).
  virtual Leg leg() const = 0;
  /// Joint angles that put `point` of the foot at `target_m` (body frame). Among several
  /// solutions inside the limits, the one closest to `current_rad`. Never NaN, never outside the
  /// joint limits, never throws for an unreachable target.
  virtual IkResult solve(const Eigen::Vector3d& target_m, FootPoint point,
                         const LegAngles& current_rad) const = 0;
  /// Forward kinematics of the same model: `point` of the foot in the body frame.
  virtual Eigen::Vector3d forward(const LegAngles& angles_rad, FootPoint point) const = 0;
};

}  // namespace pawprint
