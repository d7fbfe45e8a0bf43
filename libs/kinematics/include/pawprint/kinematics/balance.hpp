// SPDX-License-Identifier: Apache-2.0
// Balance: the centre of mass over the support polygon, and the body shift that lets one paw
// leave the floor. Gravity is along −(floor normal); floor coordinates as in stance.hpp.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint {

/// The centre of mass over the support polygon of a stance.
struct Balance {
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();        ///< body frame
  Eigen::Vector2d com_floor_m = Eigen::Vector2d::Zero();  ///< projected, floor coordinates
  std::vector<Eigen::Vector2d> support_polygon_m;         ///< floor coordinates
  double margin_m = 0.0;                                  ///< polygon_margin of the COM
};
/// With all four feet down (compute_stance) or with `lifted` off the floor.
Balance compute_balance(const RobotModel& model, const JointVector& joints,
                        std::optional<Leg> lifted = std::nullopt);

enum class ShiftStatus {
  ok,                ///< shift found (possibly zero)
  margin_too_large,  ///< the support triangle has no point that far inside
  joint_limit,       ///< no shift the three legs can make inside their limits
};
std::string_view shift_status_name(ShiftStatus status);

/// The body shift that lets one paw leave the floor.
struct LiftShift {
  ShiftStatus status = ShiftStatus::ok;
  std::string reason;
  Leg lifted = Leg::LF;
  double margin_required_m = 0.0;
  Stance stance;  ///< the three-foot stance before the shift
  Eigen::Vector3d com_before_m = Eigen::Vector3d::Zero();  ///< body frame
  Eigen::Vector3d com_after_m = Eigen::Vector3d::Zero();   ///< body frame, after the shift
  /// COM margin in the triangle of the three other feet, before and after the shift.
  double margin_before_m = 0.0;
  double margin_after_m = 0.0;
  /// Body displacement relative to the floor, in body axes: parallel to the floor, plus
  /// −lowered_m along the floor normal. The three standing feet move by −shift in the body frame.
  /// The lifted leg keeps its angles, so it moves with the body: raise it before lowering.
  Eigen::Vector3d shift_m = Eigen::Vector3d::Zero();
  double lowered_m = 0.0;      ///< how far the body had to come down for the feet to follow
  JointVector joints_after{};  ///< three legs re-solved; everything else as given
  std::array<Eigen::Vector3d, 4> ball_centre_after_m;  ///< body frame, after the shift
  std::array<Eigen::Vector3d, 4> contact_after_m;
  bool ok() const { return status == ShiftStatus::ok; }
};
/// Finds the smallest body shift (parallel to the floor, made by moving the three other feet in
/// the body frame with the exact IK) after which the centre of mass lies inside the triangle of
/// the other three contacts by at least `margin_m`. If the standing legs are too straight to
/// slide their feet that far, the body is also lowered in 5 mm steps, up to `max_lower_m`.
/// The lifted leg keeps its angles in `joints`; the leg masses that move with the feet are
/// accounted for by iterating to a fixed point.
LiftShift shift_for_lift(const RobotModel& model, const JointVector& joints, Leg lift,
                         double margin_m = 0.015, double max_lower_m = 0.04);

}  // namespace pawprint
