// SPDX-License-Identifier: Apache-2.0
// Camera geometry: the view a mapper works with (head-chain camera pose and the floor of the
// stance), pinhole projection, and the ray's floor point.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "pawprint/core/geometry.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {

/// Head-chain camera pose plus the floor of the current stance (the mappers' input).
ViewGeometry view_geometry(const RobotModel& model, const JointVector& joints,
                           const HeadAngles& head);

/// The ray (unit, camera frame: x right, y down, z optical) through pixel (u, v).
Eigen::Vector3d pixel_ray(const PinholeIntrinsics& k, const Eigen::Vector2d& pixel);
/// The pixel a camera-frame point projects to; nullopt if it is not in front of the camera.
std::optional<Eigen::Vector2d> project(const PinholeIntrinsics& k, const Eigen::Vector3d& p_cam);
/// Where the ray from the camera of `view` along `ray` (body frame, any length) meets its floor;
/// nullopt if the ray does not go down (at or above the horizon). Inline: the calibration mapper
/// calls it per pixel.
inline std::optional<Eigen::Vector3d> ray_floor_point(const ViewGeometry& view,
                                                      const Eigen::Vector3d& ray) {
  const Eigen::Vector3d& n = view.floor.normal;
  const double along = n.dot(ray);
  if (!(along < 0.0)) return std::nullopt;
  return view.camera.position_m +
         ((view.floor.offset_m - n.dot(view.camera.position_m)) / along) * ray;
}

}  // namespace pawprint
