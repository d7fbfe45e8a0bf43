// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/camera_geometry.hpp"

#include "pawprint/kinematics/motion.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint {

ViewGeometry view_geometry(const RobotModel& model, const JointVector& joints,
                           const HeadAngles& head) {
  JointVector q = joints;
  set_head_angles(q, head);  // the head moves the COM, which picks the resting triangle
  ViewGeometry v;
  v.head = head;
  v.camera = model.camera_pose(head);
  v.floor = compute_stance(model, q).floor;
  return v;
}

Eigen::Vector3d pixel_ray(const PinholeIntrinsics& k, const Eigen::Vector2d& pixel) {
  return Eigen::Vector3d((pixel.x() - k.cx_px) / k.fx_px, (pixel.y() - k.cy_px) / k.fy_px, 1.0)
      .normalized();
}

std::optional<Eigen::Vector2d> project(const PinholeIntrinsics& k, const Eigen::Vector3d& p) {
  if (!(p.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(k.cx_px + k.fx_px * p.x() / p.z(), k.cy_px + k.fy_px * p.y() / p.z());
}

}  // namespace pawprint
