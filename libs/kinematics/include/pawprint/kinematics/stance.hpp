// SPDX-License-Identifier: Apache-2.0
// Stance from the leg kinematics: where the floor is in the body frame and which feet carry the
// robot (balance.hpp: the centre of mass over them; paw_choice.hpp: which paw reaches a target;
// camera_geometry.hpp: the view the mappers use).
//
// Gravity is along −(floor normal). "Floor coordinates" are 2-D coordinates in the floor plane:
// origin below the body origin, e1 = body x projected onto the floor, e2 = normal × e1 (left).
#pragma once

#include <array>

#include <Eigen/Core>

#include "pawprint/core/geometry.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {

struct Stance {
  FloorPlane floor;            ///< body frame, normal up
  double body_height_m = 0.0;  ///< height of the body origin above the floor
  double roll_rad = 0.0;       ///< body attitude over the floor: about +x (right side down)
  double pitch_rad =
      0.0;  ///< about +y (nose down); floor normal = (−sin p, sin r cos p, cos r cos p)
  std::array<Eigen::Vector3d, 4> ball_centre_m;  ///< indexed by Leg
  std::array<Eigen::Vector3d, 4> contact_m;      ///< ball centre − radius · floor normal
  std::array<double, 4> clearance_m{};  ///< ball bottom above the floor; 0 for the feet on it
  std::array<bool, 4> support{};        ///< feet that carry the robot
};

/// The stance of the current joint angles with all four feet down: the floor is tangent to the
/// balls of the supporting feet. If the four balls are not coplanar the robot rests on the
/// three whose triangle holds the centre of mass best (the fourth then has clearance > 0).
Stance compute_stance(const RobotModel& model, const JointVector& joints);
/// The same with a given set of feet on the floor (at least three; with four, least squares).
/// Throws std::invalid_argument with fewer than three.
Stance compute_stance(const RobotModel& model, const JointVector& joints,
                      const std::array<bool, 4>& on_floor);

struct FloorFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< body origin projected onto the floor
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Projection along the normal (a point's "shadow" under gravity).
  Eigen::Vector2d to_2d(const Eigen::Vector3d& p) const;
  /// A floor-plane displacement as a body-frame vector.
  Eigen::Vector3d direction(const Eigen::Vector2d& d) const { return d.x() * e1 + d.y() * e2; }
};
FloorFrame floor_frame(const FloorPlane& floor);

}  // namespace pawprint
