// SPDX-License-Identifier: Apache-2.0
// One link shape of the robot description (`shapes:`): given at the zero pose in body
// coordinates, carried by one link (or the trunk). Posed by body_shapes.hpp.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "pawprint/core/types.hpp"

namespace pawprint {

enum class ShapeKind { sphere, capsule, box };

struct LinkShape {
  std::string name;              ///< e.g. "lf_shank"; unique in the description
  std::optional<JointId> link;   ///< the joint whose link carries it; nullopt: the trunk
  ShapeKind kind = ShapeKind::sphere;
  Eigen::Vector3d a_m = Eigen::Vector3d::Zero();  ///< sphere/box centre; capsule end point
  Eigen::Vector3d b_m = Eigen::Vector3d::Zero();  ///< capsule's other end point
  double radius_m = 0.0;                          ///< sphere, capsule
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();  ///< box, body axes at the zero pose
  bool collides = false;  ///< the simulator makes it a contact geom (paws, trunk, head)
  /// How the simulator draws it (red, green, blue, alpha in [0, 1]); the shell colour by default.
  std::array<double, 4> rgba = {0.82, 0.82, 0.85, 1.0};
};

/// "sphere", "capsule", "box".
const char* shape_kind_name(ShapeKind kind);

}  // namespace pawprint
