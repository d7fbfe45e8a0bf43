// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/stance.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "pawprint/kinematics/polygon.hpp"

namespace pawprint {
namespace {

std::array<Eigen::Vector3d, 4> ball_centres(const RobotModel& model, const JointVector& joints) {
  std::array<Eigen::Vector3d, 4> b;
  for (const Leg leg : kAllLegs) {
    b[static_cast<std::size_t>(leg)] =
        model.foot_point(leg, leg_angles(joints, leg), FootPoint::ball_centre);
  }
  return b;
}

// The stance for a plane n·x = offset through the supporting ball centres.
Stance make_stance(const RobotModel& model, const std::array<Eigen::Vector3d, 4>& balls,
                   Eigen::Vector3d n, double ball_offset, const std::array<bool, 4>& support) {
  const double r = model.ball_radius_m();
  Stance s;
  s.floor.normal = n;
  s.floor.offset_m = ball_offset - r;
  s.body_height_m = -s.floor.offset_m;
  s.roll_rad = std::atan2(n.y(), n.z());
  s.pitch_rad = std::atan2(-n.x(), std::hypot(n.y(), n.z()));
  for (std::size_t i = 0; i < 4; ++i) {
    s.ball_centre_m[i] = balls[i];
    s.contact_m[i] = balls[i] - r * n;
    s.clearance_m[i] = std::max(0.0, n.dot(balls[i]) - ball_offset);
    s.support[i] = support[i];
  }
  return s;
}

// Plane through three points with the normal pointing to body +z; false if degenerate.
bool plane3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
            Eigen::Vector3d& n, double& offset) {
  n = (b - a).cross(c - a);
  if (n.norm() < 1e-12) return false;
  n.normalize();
  if (n.z() < 0.0) n = -n;
  if (n.z() < 1e-6) return false;  // a "floor" seen edge-on is no floor
  offset = n.dot(a);
  return true;
}

}  // namespace

Eigen::Vector2d FloorFrame::to_2d(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - origin;
  return Eigen::Vector2d(d.dot(e1), d.dot(e2));
}

FloorFrame floor_frame(const FloorPlane& floor) {
  FloorFrame f;
  f.normal = floor.normal.normalized();
  f.origin = f.normal * floor.offset_m;
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - f.normal * f.normal.x();
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitY() - f.normal * f.normal.y();
  f.e1 = x.normalized();
  f.e2 = f.normal.cross(f.e1);
  return f;
}

Stance compute_stance(const RobotModel& model, const JointVector& joints) {
  const auto balls = ball_centres(model, joints);
  const Eigen::Vector3d com = model.centre_of_mass(joints);
  // The robot rests on a face of the lower hull of the four balls: a triple with the fourth not
  // below its plane. Of those, the one whose triangle holds the centre of mass best.
  bool found = false;
  double best_margin = -std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();
  double best_offset = 0.0;
  std::size_t best_omit = 0;
  for (std::size_t omit = 0; omit < 4; ++omit) {
    std::array<std::size_t, 3> idx{};
    for (std::size_t i = 0, k = 0; i < 4; ++i) {
      if (i != omit) idx[k++] = i;
    }
    Eigen::Vector3d n;
    double offset = 0.0;
    if (!plane3(balls[idx[0]], balls[idx[1]], balls[idx[2]], n, offset)) continue;
    if (n.dot(balls[omit]) - offset < -1e-9) continue;  // the fourth ball would be below the floor
    FloorPlane plane{n, offset};
    const FloorFrame f = floor_frame(plane);
    std::vector<Eigen::Vector2d> tri;
    for (const std::size_t i : idx) tri.push_back(f.to_2d(balls[i]));
    const double margin = polygon_margin(convex_hull(tri), f.to_2d(com));
    if (!found || margin > best_margin) {
      found = true;
      best_margin = margin;
      best_n = n;
      best_offset = offset;
      best_omit = omit;
    }
  }
  if (!found) return compute_stance(model, joints, {true, true, true, true});
  std::array<bool, 4> support{true, true, true, true};
  if (best_n.dot(balls[best_omit]) - best_offset > 1e-6) support[best_omit] = false;
  return make_stance(model, balls, best_n, best_offset, support);
}

Stance compute_stance(const RobotModel& model, const JointVector& joints,
                      const std::array<bool, 4>& on_floor) {
  const auto balls = ball_centres(model, joints);
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t i = 0; i < 4; ++i) {
    if (on_floor[i]) pts.push_back(balls[i]);
  }
  if (pts.size() < 3) throw std::invalid_argument("compute_stance: needs three feet on the floor");
  Eigen::Vector3d n;
  double offset = 0.0;
  if (pts.size() == 3) {
    if (!plane3(pts[0], pts[1], pts[2], n, offset)) {
      throw std::invalid_argument("compute_stance: the three feet are collinear");
    }
  } else {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : pts) centroid += p;
    centroid /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - centroid) * (p - centroid).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    n = eig.eigenvectors().col(0).normalized();  // smallest eigenvalue: the plane normal
    if (n.z() < 0.0) n = -n;
    offset = n.dot(centroid);
  }
  return make_stance(model, balls, n, offset, on_floor);
}
}  // namespace pawprint
