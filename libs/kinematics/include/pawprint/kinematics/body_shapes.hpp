// SPDX-License-Identifier: Apache-2.0
// The robot's own body as the head camera sees it: the link shapes of the robot description
// (`shapes:` in configs/robots/ers7.yaml), posed by the joints. One home for "which part of the
// robot is in front of the camera": the per-frame self-occlusion mask, the reach zone's
// visibility test and the simulator's geoms all use these shapes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/geometry.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/link_shape.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {

/// A link shape posed in the body frame for one set of joint angles.
struct PosedShape {
  const LinkShape* shape = nullptr;  ///< the description's shape (name, link)
  ShapeKind kind = ShapeKind::sphere;
  Eigen::Vector3d a_m = Eigen::Vector3d::Zero();  ///< sphere/box centre; capsule end point
  Eigen::Vector3d b_m = Eigen::Vector3d::Zero();  ///< capsule's other end point
  double radius_m = 0.0;                          ///< sphere, capsule
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< box: its axes (columns), body frame
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();  ///< box, along `axes`
};

/// Every shape of the description posed by `joints` (legs) and `head` (the head chain).
std::vector<PosedShape> pose_shapes(const RobotModel& model, const JointVector& joints,
                                    const HeadAngles& head);

/// Distance along the unit ray `dir` from `origin` at which it first enters a posed shape, if
/// that is at most `max_m`; shapes containing `origin` are ignored (the camera sits inside the
/// head's shell).
std::optional<double> first_hit(const std::vector<PosedShape>& shapes,
                                const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                double max_m);

/// True if a posed shape lies on the straight segment between the two points (excluding the
/// last `end_clearance_m` before `to`: a floor point under the paw's ball is hidden by the ball,
/// but a point the ball merely touches is not).
/// first_hit, also naming the shape it enters.
struct ShapeHit {
  double distance_m = 0.0;
  const PosedShape* shape = nullptr;  ///< an element of the `shapes` passed in
};
std::optional<ShapeHit> first_hit_shape(const std::vector<PosedShape>& shapes,
                                        const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                        double max_m);

bool segment_blocked(const std::vector<PosedShape>& shapes, const Eigen::Vector3d& from,
                     const Eigen::Vector3d& to, double end_clearance_m = 1e-4);

/// The robot's own silhouette in the head camera's image: 1 where the pixel's ray (pixel_ray of
/// `intrinsics`) first meets a part of the robot before the floor, 0 elsewhere.
struct Silhouette {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> mask;  ///< row-major, width_px × height_px
  bool at(int u, int v) const {
    return u >= 0 && v >= 0 && u < width_px && v < height_px &&
           mask[static_cast<std::size_t>(v) * static_cast<std::size_t>(width_px) +
                static_cast<std::size_t>(u)] != 0;
  }
  bool empty() const;  ///< no robot pixel at all
};
Silhouette robot_silhouette(const RobotModel& model, const JointVector& joints,
                            const HeadAngles& head, const PinholeIntrinsics& intrinsics,
                            int width_px, int height_px);

/// A rectangle of pixels, bounds included.
struct PixelRect {
  int u_min = 0;
  int v_min = 0;
  int u_max = -1;
  int v_max = -1;
};

/// The silhouette of already posed shapes seen from `camera` (body frame), computed only inside
/// `regions` (every pixel when null; pixels outside the regions are 0). Each shape is tested
/// only on the pixels its bounding sphere projects to, so the cost grows with the robot's area
/// in the image, not with the image size times the shape count.
Silhouette shapes_silhouette(const std::vector<PosedShape>& shapes, const CameraPose& camera,
                             const PinholeIntrinsics& intrinsics, int width_px, int height_px,
                             const std::vector<PixelRect>* regions = nullptr);

/// The links (by name: "trunk", "lf_thigh", "lf_shank", "lf_paw", ..., "neck", "head") that have
/// no shape of that name in the description; empty when the description is complete. Required:
/// trunk; per leg <leg>_thigh, <leg>_shank, <leg>_paw; neck, head (the J1 spheres are optional).
std::vector<std::string> missing_link_shapes(const RobotDescription& description);

}  // namespace pawprint
