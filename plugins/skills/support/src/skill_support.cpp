// SPDX-License-Identifier: Apache-2.0
#include "pawprint/skills/skill_support.hpp"

#include <cmath>

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"

namespace pawprint::skills {

std::optional<Eigen::Vector3d> detection_floor_point(const RobotModel& model,
                                                     const ViewGeometry& view, const Detection& d) {
  if (d.floor.from_outline) return d.floor.centre_m;
  return ray_floor_point(view,
                         view.camera.axes * pixel_ray(model.camera().intrinsics(), d.centre_px));
}

JointVector commanded_joints(const SkillTick& t) {
  if (const auto* q = t.blackboard.find<JointVector>(key::kCommanded)) return *q;
  return t.tick.sensors.joint_rad;
}

JointVector send_joints(SkillTick& t, const RobotModel& model, const JointVector& q,
                        const JointMask& mask, double speed_cap_rad_s,
                        const std::string& producer) {
  const JointVector sent =
      limit_rate(model, commanded_joints(t), q, mask, t.tick.period_s, speed_cap_rad_s);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (mask[i]) t.tick.command.set(static_cast<JointId>(i), sent[i], producer);
  }
  t.blackboard.set(key::kCommanded, sent);
  return sent;
}

double target_spread_m(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 2) return 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p.head<2>();
  mean /= static_cast<double>(points.size());
  double sum_sq = 0.0;
  for (const Eigen::Vector3d& p : points) sum_sq += (p.head<2>() - mean).squaredNorm();
  return std::sqrt(sum_sq / static_cast<double>(points.size()));
}

std::array<Eigen::Vector3d, 4> paw_contacts(const RobotModel& model, const JointVector& joints) {
  std::array<Eigen::Vector3d, 4> out;
  for (Leg leg : kAllLegs) {
    out[static_cast<std::size_t>(leg)] =
        model.foot_point(leg, leg_angles(joints, leg), FootPoint::contact);
  }
  return out;
}

Eigen::Vector3d reanchor_to_standing_feet(const Eigen::Vector3d& point_then,
                                          const std::array<Eigen::Vector3d, 4>& feet_then,
                                          const std::array<Eigen::Vector3d, 4>& feet_now,
                                          Leg lifted) {
  Eigen::Vector3d moved = Eigen::Vector3d::Zero();
  for (Leg l : kAllLegs) {
    if (l == lifted) continue;
    const auto i = static_cast<std::size_t>(l);
    moved += (feet_now[i] - feet_then[i]) / 3.0;
  }
  return point_then + moved;
}

const RobotModel& robot_of(const Plugin& skill) {
  if (!skill.context().robot) {
    throw PluginError(skill.context().plugin + " (" + skill.context().instance +
                      "): the config has no robot description; add\n  robot:\n    description: "
                      "<path to configs/robots/ers7.yaml>");
  }
  return *skill.context().robot;
}

}  // namespace pawprint::skills
