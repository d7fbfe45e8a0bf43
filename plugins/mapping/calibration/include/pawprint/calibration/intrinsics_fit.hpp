// SPDX-License-Identifier: Apache-2.0
// Intrinsic calibration (the origin report's §3.2, docs/background.md §8): pinhole fx, fy, cx, cy
// from observations of
// floor points at known body-frame positions, with the camera pose known from the head-chain
// kinematics. For a known pose the projection u = cx + fx·x/z, v = cy + fy·y/z is linear in
// (fx, cx) and in (fy, cy), so linear least squares gives the exact minimiser of the squared
// reprojection error. Used by `pawprint calibrate`.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "pawprint/core/floor_mapper.hpp"

namespace pawprint::calibration {

struct IntrinsicsObservation {
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< body frame
  CameraPose camera;                                  ///< camera pose when it was seen
};

struct IntrinsicsFit {
  double fx_px = 0.0, fy_px = 0.0, cx_px = 0.0, cy_px = 0.0;
  double rms_reprojection_px = 0.0;
  double max_reprojection_px = 0.0;
  int used = 0;  ///< observations in front of the camera
};

/// Throws std::invalid_argument with fewer than 3 usable observations or a degenerate set (all
/// points on one image column or row).
IntrinsicsFit fit_intrinsics(const std::vector<IntrinsicsObservation>& observations);

}  // namespace pawprint::calibration
