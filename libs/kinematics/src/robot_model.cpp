// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/robot_model.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "pawprint/kinematics/leg_ik.hpp"

namespace pawprint {
namespace {

// Rigid motion of one revolute joint (rotation about the line through `point` along `axis`).
Eigen::Matrix4d joint_transform(const JointSpec& j, double q) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  t.topLeftCorner<3, 3>() = r;
  t.topRightCorner<3, 1>() = j.point_m - r * j.point_m;
  return t;
}

Eigen::Vector3d apply(const Eigen::Matrix4d& t, const Eigen::Vector3d& x) {
  return t.topLeftCorner<3, 3>() * x + t.topRightCorner<3, 1>();
}

void check_joint(const JointSpec& j, const std::string& who) {
  if (!j.point_m.allFinite() || !j.axis.allFinite()) {
    throw std::invalid_argument(who + ": non-finite point or axis");
  }
  if (std::abs(j.axis.norm() - 1.0) > 1e-6) {
    throw std::invalid_argument(who + ": the axis is not a unit vector");
  }
  if (!(j.limits.min_rad < j.limits.max_rad)) {
    throw std::invalid_argument(who + ": the lower limit is not below the upper limit");
  }
  for (const PointMass& m : j.masses) {
    if (!(m.mass_kg >= 0.0) || !m.com_m.allFinite()) {
      throw std::invalid_argument(who + ": bad mass '" + m.name + "'");
    }
  }
}

}  // namespace

RobotModel::RobotModel(RobotDescription description) : d_(std::move(description)) {
  for (std::size_t i = 0; i < 4; ++i) {
    LegSpec& leg = d_.legs[i];
    if (leg.leg != static_cast<Leg>(i)) {
      throw std::invalid_argument("legs must be given in the order LF, RF, LH, RH");
    }
    for (int k = 0; k < 3; ++k) {
      JointSpec& j = leg.joints[k];
      check_joint(j, std::string(leg_name(leg.leg)) + ".j" + std::to_string(k + 1));
      j.axis.normalize();
      j.id = leg_joint(leg.leg, k);
    }
    ik_[i] = std::make_unique<LegIk>(leg, d_.ball_radius_m);
  }
  const JointId head_ids[3] = {JointId::head_tilt, JointId::head_pan, JointId::head_nod};
  for (int k = 0; k < 3; ++k) {
    JointSpec& j = d_.head.joints[k];
    check_joint(j, "head." + std::string(joint_name(head_ids[k])));
    j.axis.normalize();
    j.id = head_ids[k];
  }
  const Eigen::Matrix3d& axes = d_.head.camera_axes;
  if ((axes.transpose() * axes - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      axes.determinant() < 0.0) {
    throw std::invalid_argument(
        "head.camera: right, down and optical_axis must be orthonormal and right-handed");
  }
  if (!(d_.ball_radius_m >= 0.0)) throw std::invalid_argument("ball radius must be >= 0");
  for (const JointId id : {JointId::tail_tilt, JointId::tail_pan, JointId::mouth}) {
    auto found = d_.other_joints.find(id);
    if (found == d_.other_joints.end()) {
      throw std::invalid_argument("no limits for joint " + std::string(joint_name(id)));
    }
    if (!(found->second.limits.min_rad < found->second.limits.max_rad)) {
      throw std::invalid_argument(std::string(joint_name(id)) +
                                  ": the lower limit is not below the upper limit");
    }
  }
  if (!d_.default_posture.empty() && d_.postures.count(d_.default_posture) == 0) {
    throw std::invalid_argument("default posture '" + d_.default_posture + "' is not defined");
  }

  for (std::size_t i = 0; i < d_.shapes.size(); ++i) {
    const LinkShape& s = d_.shapes[i];
    const std::string who = "shape '" + s.name + "'";
    for (std::size_t j = 0; j < i; ++j) {
      if (d_.shapes[j].name == s.name) throw std::invalid_argument(who + ": duplicate name");
    }
    if (s.link && (*s.link == JointId::tail_tilt || *s.link == JointId::tail_pan ||
                   *s.link == JointId::mouth || *s.link == JointId::count)) {
      throw std::invalid_argument(who + ": its link must be the trunk, a leg or a head joint");
    }
    if (!s.a_m.allFinite() || !s.b_m.allFinite()) {
      throw std::invalid_argument(who + ": non-finite point");
    }
    if (s.kind == ShapeKind::box ? !(s.half_size_m.minCoeff() > 0.0)
                                 : !(s.radius_m > 0.0 && std::isfinite(s.radius_m))) {
      throw std::invalid_argument(who + ": its size must be > 0");
    }
  }

  total_mass_kg_ = 0.0;
  for (const PointMass& m : d_.body_masses) total_mass_kg_ += m.mass_kg;
  for (const LegSpec& leg : d_.legs) {
    for (const JointSpec& j : leg.joints) {
      for (const PointMass& m : j.masses) total_mass_kg_ += m.mass_kg;
    }
  }
  for (const JointSpec& j : d_.head.joints) {
    for (const PointMass& m : j.masses) total_mass_kg_ += m.mass_kg;
  }
}

RobotModel::~RobotModel() = default;

const JointLimits& RobotModel::limits(JointId joint) const {
  switch (joint) {
    case JointId::head_tilt:
      return d_.head.joints[0].limits;
    case JointId::head_pan:
      return d_.head.joints[1].limits;
    case JointId::head_nod:
      return d_.head.joints[2].limits;
    case JointId::tail_tilt:
    case JointId::tail_pan:
    case JointId::mouth:
      return d_.other_joints.at(joint).limits;
    case JointId::count:
      break;
    default: {
      const std::size_t k = index_of(joint) - index_of(JointId::lf_j1);
      return d_.legs[k / 3].joints[k % 3].limits;
    }
  }
  throw std::out_of_range("RobotModel::limits: not a joint");
}

double RobotModel::max_speed_rad_s(JointId joint) const {
  switch (joint) {
    case JointId::head_tilt:
      return d_.head.joints[0].max_speed_rad_s;
    case JointId::head_pan:
      return d_.head.joints[1].max_speed_rad_s;
    case JointId::head_nod:
      return d_.head.joints[2].max_speed_rad_s;
    case JointId::tail_tilt:
    case JointId::tail_pan:
    case JointId::mouth:
      return d_.other_joints.at(joint).max_speed_rad_s;
    case JointId::count:
      break;
    default: {
      const std::size_t k = index_of(joint) - index_of(JointId::lf_j1);
      return d_.legs[k / 3].joints[k % 3].max_speed_rad_s;
    }
  }
  throw std::out_of_range("RobotModel::max_speed_rad_s: not a joint");
}

JointVector RobotModel::clamp(const JointVector& joints) const {
  JointVector out = joints;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    out[i] = limits(static_cast<JointId>(i)).clamp(joints[i]);
  }
  return out;
}

const JointVector& RobotModel::posture(const std::string& name) const {
  auto found = d_.postures.find(name);
  if (found != d_.postures.end()) return found->second;
  std::string known;
  for (const auto& [n, _] : d_.postures) known += (known.empty() ? "" : ", ") + n;
  throw std::out_of_range("no posture '" + name + "' (known: " + known + ")");
}

LegPoints RobotModel::leg_points(Leg leg, const LegAngles& q) const {
  const LegSpec& s = this->leg(leg);
  const Eigen::Matrix4d t1 = joint_transform(s.joints[0], q[0]);
  const Eigen::Matrix4d t12 = t1 * joint_transform(s.joints[1], q[1]);
  const Eigen::Matrix4d t123 = t12 * joint_transform(s.joints[2], q[2]);
  LegPoints p;
  p.knee_m = apply(t12, s.joints[2].point_m);
  p.ball_centre_m = apply(t123, s.ball_centre_m);
  p.contact_m = p.ball_centre_m - d_.ball_radius_m * Eigen::Vector3d::UnitZ();
  return p;
}

Eigen::Vector3d RobotModel::foot_point(Leg leg, const LegAngles& angles_rad,
                                       FootPoint point) const {
  return leg_ik(leg).forward(angles_rad, point);
}

Eigen::Matrix4d RobotModel::leg_link_transform(Leg leg, const LegAngles& q, int index) const {
  if (index < 0 || index > 2) throw std::out_of_range("leg_link_transform: index 0..2");
  const LegSpec& s = this->leg(leg);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int k = 0; k <= index; ++k) t = t * joint_transform(s.joints[k], q[k]);
  return t;
}

Eigen::Matrix4d RobotModel::head_link_transform(const HeadAngles& head, int index) const {
  if (index < 0 || index > 2) throw std::out_of_range("head_link_transform: index 0..2");
  const double q[3] = {head.tilt_rad, head.pan_rad, head.nod_rad};
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int k = 0; k <= index; ++k) t = t * joint_transform(d_.head.joints[k], q[k]);
  return t;
}

CameraPose RobotModel::camera_pose(const HeadAngles& head) const {
  const Eigen::Matrix4d t = head_link_transform(head, 2);
  CameraPose pose;
  pose.position_m = apply(t, d_.head.camera_position_m);
  pose.axes = t.topLeftCorner<3, 3>() * d_.head.camera_axes;
  return pose;
}

IkResult RobotModel::solve_leg(Leg leg, const Eigen::Vector3d& target_m, FootPoint point,
                               const LegAngles& current_rad) const {
  return leg_ik(leg).solve(target_m, point, current_rad);
}

Eigen::Vector3d RobotModel::centre_of_mass(const JointVector& joints) const {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const PointMass& m : d_.body_masses) moment += m.mass_kg * m.com_m;
  for (const LegSpec& s : d_.legs) {
    const LegAngles q = leg_angles(joints, s.leg);
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (int k = 0; k < 3; ++k) {
      t = t * joint_transform(s.joints[k], q[k]);
      for (const PointMass& m : s.joints[k].masses) moment += m.mass_kg * apply(t, m.com_m);
    }
  }
  const HeadAngles h = head_angles(joints);
  const double hq[3] = {h.tilt_rad, h.pan_rad, h.nod_rad};
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int k = 0; k < 3; ++k) {
    t = t * joint_transform(d_.head.joints[k], hq[k]);
    for (const PointMass& m : d_.head.joints[k].masses) moment += m.mass_kg * apply(t, m.com_m);
  }
  return total_mass_kg_ > 0.0 ? Eigen::Vector3d(moment / total_mass_kg_) : Eigen::Vector3d::Zero();
}

LegAngles leg_angles(const JointVector& joints, Leg leg) {
  return LegAngles(joints[index_of(leg_joint(leg, 0))], joints[index_of(leg_joint(leg, 1))],
                   joints[index_of(leg_joint(leg, 2))]);
}

void set_leg_angles(JointVector& joints, Leg leg, const LegAngles& angles_rad) {
  for (int k = 0; k < 3; ++k) joints[index_of(leg_joint(leg, k))] = angles_rad[k];
}

HeadAngles head_angles(const JointVector& joints) {
  HeadAngles h;
  h.tilt_rad = joints[index_of(JointId::head_tilt)];
  h.pan_rad = joints[index_of(JointId::head_pan)];
  h.nod_rad = joints[index_of(JointId::head_nod)];
  return h;
}

void set_head_angles(JointVector& joints, const HeadAngles& head) {
  joints[index_of(JointId::head_tilt)] = head.tilt_rad;
  joints[index_of(JointId::head_pan)] = head.pan_rad;
  joints[index_of(JointId::head_nod)] = head.nod_rad;
}

std::filesystem::path default_robot_description_path(const std::filesystem::path& hint) {
  namespace fs = std::filesystem;
  const fs::path relative = fs::path("configs") / "robots" / "ers7.yaml";
  if (const char* env = std::getenv("PAWPRINT_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env) / relative;
  }
#if defined(__linux__)
  // An installed tool: <prefix>/bin/pawprint next to <prefix>/share/pawprint/robots/.
  {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path installed =
        exe.parent_path().parent_path() / "share" / "pawprint" / "robots" / relative.filename();
    if (!ec && fs::exists(installed, ec)) return installed;
  }
#endif
  if (std::error_code ec; !hint.empty() && fs::exists(hint / relative, ec)) return hint / relative;
  auto search_up = [&](fs::path dir) -> std::optional<fs::path> {
    std::error_code ec;
    for (int depth = 0; depth < 12 && !dir.empty(); ++depth) {
      if (fs::exists(dir / relative, ec)) return dir / relative;
      if (dir == dir.parent_path()) break;
      dir = dir.parent_path();
    }
    return std::nullopt;
  };
#if defined(__linux__)
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    if (auto found = search_up(exe.parent_path())) return *found;
  }
#endif
  std::error_code cwd_ec;
  const fs::path cwd = fs::current_path(cwd_ec);
  if (!cwd_ec) {
    if (auto found = search_up(cwd)) return *found;
  }
  return relative;
}

}  // namespace pawprint
