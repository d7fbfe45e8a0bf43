// SPDX-License-Identifier: Apache-2.0
// Geometric value types shared by the stages, the kinematics library and the tools: the camera
// pose, the floor plane and the view geometry a mapper works with, pinhole intrinsics, and the
// result of an IK solve. Plain data only; the computations live in pawprint/kinematics/.
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "pawprint/core/types.hpp"

namespace pawprint {

/// The camera's pose in the body frame.
struct CameraPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /// Columns: image-right (x), image-down (y) and optical axis (z) directions, in the body frame.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

/// The floor plane in the body frame: points p with normal · p = offset_m; normal points up.
struct FloorPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0.0;
};

/// Everything a mapper may use about the current view.
struct ViewGeometry {
  HeadAngles head;    ///< head joint angles at capture
  CameraPose camera;  ///< from the head-chain kinematics
  FloorPlane floor;   ///< from the stance (leg kinematics of the current joint angles)
};

/// Pinhole intrinsics. Pixel coordinates as in core/image.hpp: u right, v down, pixel centres at
/// integer coordinates (the top-left pixel's centre is (0, 0)), so a W×H image's centre is
/// ((W−1)/2, (H−1)/2).
/// A camera-frame direction (x right, y down, z optical) projects to
///   u = cx + fx·x/z,  v = cy + fy·y/z.
struct PinholeIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  /// Bouguet/OpenCV order k1, k2, p1, p2, k3. Stored for reference; this model does not apply it.
  std::array<double, 5> distortion{};
};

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

}  // namespace pawprint
