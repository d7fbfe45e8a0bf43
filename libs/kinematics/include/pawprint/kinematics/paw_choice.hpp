// SPDX-License-Identifier: Apache-2.0
// Which front paw reaches a floor target: each paw's balance shift and IK after it, the closer
// usable one chosen, with the reasons in words.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "pawprint/core/geometry.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {

/// One front paw as a candidate to reach a floor target.
struct PawOption {
  Leg leg = Leg::LF;
  bool usable = false;      ///< a balance shift exists and the paw reaches after it
  double distance_m = 0.0;  ///< from the paw's contact point now to the target
  LiftShift balance;        ///< the shift that lifting this paw needs
  IkResult reach;           ///< ball centre over the target, after that shift
  std::string reason;
};
struct PawChoice {
  std::optional<Leg> chosen;
  std::array<PawOption, 2> options;  ///< LF, RF
  std::string reason;                ///< why the chosen one, and why not the other
};
/// Which front paw should put its contact point on `target_m` (a floor point, body frame): one
/// that can lift with a balance shift of `margin_m` and reach after it; of two, the closer.
PawChoice choose_reaching_paw(const RobotModel& model, const JointVector& joints,
                              const Eigen::Vector3d& target_m, double margin_m = 0.015);

}  // namespace pawprint
