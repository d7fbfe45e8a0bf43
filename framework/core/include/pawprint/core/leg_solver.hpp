// SPDX-License-Identifier: Apache-2.0
// Reach stage: a foot target in the body frame → one leg's joint angles, with a status.
#pragma once

#include <Eigen/Core>

#include "pawprint/core/geometry.hpp"
#include "pawprint/core/plugin.hpp"
#include "pawprint/core/types.hpp"

namespace pawprint {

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
