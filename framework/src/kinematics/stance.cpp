// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/stance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace pawprint {
namespace {

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1e3);
  return buf;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d closest_on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

// Closest point of a convex counter-clockwise polygon (its inside included) to p.
Eigen::Vector2d closest_in_polygon(const std::vector<Eigen::Vector2d>& poly,
                                   const Eigen::Vector2d& p) {
  if (polygon_margin(poly, p) >= 0.0) return p;
  Eigen::Vector2d best = poly.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d q = closest_on_segment(poly[i], poly[(i + 1) % poly.size()], p);
    if ((q - p).norm() < best_d) {
      best_d = (q - p).norm();
      best = q;
    }
  }
  return best;
}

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

std::vector<Eigen::Vector2d> triangle_of(const FloorFrame& f, const Stance& s, Leg lifted) {
  std::vector<Eigen::Vector2d> pts;
  for (const Leg leg : kAllLegs) {
    if (leg != lifted) pts.push_back(f.to_2d(s.contact_m[static_cast<std::size_t>(leg)]));
  }
  return convex_hull(pts);
}

}  // namespace

std::string_view shift_status_name(ShiftStatus status) {
  switch (status) {
    case ShiftStatus::ok:
      return "ok";
    case ShiftStatus::margin_too_large:
      return "margin_too_large";
    case ShiftStatus::joint_limit:
      return "joint_limit";
  }
  return "?";
}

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

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                          return (a - b).norm() < 1e-12;
                        }),
            pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower hull
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {  // upper hull
    while (k >= t && cross2(hull[k - 1] - hull[k - 2], pts[i - 1] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double polygon_margin(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.empty()) return -std::numeric_limits<double>::infinity();
  if (poly.size() < 3) {
    const Eigen::Vector2d q = poly.size() == 1 ? poly[0] : closest_on_segment(poly[0], poly[1], p);
    return -(q - p).norm();
  }
  bool inside = true;
  double inner = std::numeric_limits<double>::infinity();
  double outer = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double len = (b - a).norm();
    if (len <= 0.0) continue;
    const double signed_distance = cross2(b - a, p - a) / len;  // > 0 left of a→b = inside
    if (signed_distance < 0.0) inside = false;
    inner = std::min(inner, signed_distance);
    outer = std::min(outer, (closest_on_segment(a, b, p) - p).norm());
  }
  return inside ? inner : -outer;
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

Balance compute_balance(const RobotModel& model, const JointVector& joints,
                        std::optional<Leg> lifted) {
  std::array<bool, 4> on{true, true, true, true};
  if (lifted) on[static_cast<std::size_t>(*lifted)] = false;
  const Stance s = lifted ? compute_stance(model, joints, on) : compute_stance(model, joints);
  const FloorFrame f = floor_frame(s.floor);
  Balance b;
  b.com_m = model.centre_of_mass(joints);
  b.com_floor_m = f.to_2d(b.com_m);
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < 4; ++i) {
    if (s.support[i]) pts.push_back(f.to_2d(s.contact_m[i]));
  }
  b.support_polygon_m = convex_hull(pts);
  b.margin_m = polygon_margin(b.support_polygon_m, b.com_floor_m);
  return b;
}

LiftShift shift_for_lift(const RobotModel& model, const JointVector& joints, Leg lift,
                         double margin_m, double max_lower_m) {
  LiftShift r;
  r.lifted = lift;
  r.margin_required_m = margin_m;
  r.joints_after = joints;
  std::array<bool, 4> on{true, true, true, true};
  on[static_cast<std::size_t>(lift)] = false;
  r.stance = compute_stance(model, joints, on);
  r.ball_centre_after_m = r.stance.ball_centre_m;
  r.contact_after_m = r.stance.contact_m;
  const FloorFrame f = floor_frame(r.stance.floor);
  const std::vector<Eigen::Vector2d> tri = triangle_of(f, r.stance, lift);
  r.com_before_m = model.centre_of_mass(joints);
  r.com_after_m = r.com_before_m;
  const Eigen::Vector2d p0 = f.to_2d(r.com_before_m);
  r.margin_before_m = polygon_margin(tri, p0);
  r.margin_after_m = r.margin_before_m;

  // Offsetting a triangle's sides inward by m gives the triangle scaled about the incentre by
  // (ρ − m)/ρ, where ρ is the inradius. Aim a little deeper than asked so rounding cannot fail it.
  const double goal_margin = margin_m + 1e-4;
  const double a = (tri[1] - tri[2]).norm(), b = (tri[2] - tri[0]).norm(),
               c = (tri[0] - tri[1]).norm();
  const Eigen::Vector2d incentre = (a * tri[0] + b * tri[1] + c * tri[2]) / (a + b + c);
  const double area = 0.5 * std::abs(cross2(tri[1] - tri[0], tri[2] - tri[0]));
  const double inradius = 2.0 * area / (a + b + c);
  if (!(goal_margin < inradius)) {
    r.status = ShiftStatus::margin_too_large;
    r.reason = "the triangle of the other three feet has no point " + mm(margin_m) +
               " inside it (its inradius is " + mm(inradius) + ")";
    return r;
  }
  std::vector<Eigen::Vector2d> inset;
  for (const auto& v : tri)
    inset.push_back(incentre + (v - incentre) * (1.0 - goal_margin / inradius));

  // Goals in order of shift size: the nearest point of the inset triangle first, then its
  // boundary every millimetre, in case the nearest one needs more than the joint limits allow.
  std::vector<Eigen::Vector2d> goals{closest_in_polygon(inset, p0)};
  if (polygon_margin(inset, p0) < 0.0) {
    std::vector<Eigen::Vector2d> ring;
    for (std::size_t i = 0; i < 3; ++i) {
      const Eigen::Vector2d& s = inset[i];
      const Eigen::Vector2d& e = inset[(i + 1) % 3];
      const int steps = std::max(1, static_cast<int>((e - s).norm() / 1e-3));
      for (int k = 0; k < steps; ++k)
        ring.push_back(s + (e - s) * (static_cast<double>(k) / steps));
    }
    std::sort(ring.begin(), ring.end(), [&](const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
      return (x - p0).squaredNorm() < (y - p0).squaredNorm();
    });
    goals.insert(goals.end(), ring.begin(), ring.end());
  }

  // Nearly straight standing legs cannot slide their feet far at the same height, so if no
  // goal works at this height the body is lowered (the three feet move up in the body frame)
  // 5 mm at a time. The first height with a feasible goal wins, and the nearest goal there.
  std::string first_failure;
  const int lower_steps = static_cast<int>(std::floor(max_lower_m / 0.005 + 1e-9));
  for (int step = 0; step <= lower_steps; ++step) {
    const double drop = 0.005 * step;
    for (const Eigen::Vector2d& goal : goals) {
      Eigen::Vector2d shift = goal - p0;
      JointVector q = joints;
      bool feasible = true;
      bool converged = false;
      Eigen::Vector2d effective = p0;
      for (int iteration = 0; iteration < 60 && feasible; ++iteration) {
        const Eigen::Vector3d shift3 = f.direction(shift) - drop * f.normal;
        for (const Leg leg : kAllLegs) {
          if (leg == lift) continue;
          const std::size_t i = static_cast<std::size_t>(leg);
          const IkResult ik = model.solve_leg(leg, r.stance.ball_centre_m[i] - shift3,
                                              FootPoint::ball_centre, leg_angles(q, leg));
          if (!ik.ok()) {
            if (first_failure.empty()) {
              first_failure = std::string(leg_name(leg)) + " cannot follow a " + mm(shift.norm()) +
                              " shift (" + std::string(ik_status_name(ik.status)) + ", misses by " +
                              mm(ik.residual_m) + ")";
            }
            feasible = false;
            break;
          }
          set_leg_angles(q, leg, ik.angles_rad);
        }
        if (!feasible) break;
        // The COM relative to the (moved) triangle: the body moved by +shift over the floor.
        effective = f.to_2d(model.centre_of_mass(q)) + shift;
        const Eigen::Vector2d error = goal - effective;
        if (error.norm() < 1e-7) {
          converged = true;
          break;
        }
        shift += error;  // the leg masses follow the feet, so the COM moves less than the body
      }
      if (!feasible || !converged) continue;
      r.status = ShiftStatus::ok;
      r.shift_m = f.direction(shift) - drop * f.normal;
      r.lowered_m = drop;
      r.joints_after = q;
      r.com_after_m = model.centre_of_mass(q);
      r.margin_after_m = polygon_margin(tri, effective);
      for (const Leg leg : kAllLegs) {
        const std::size_t i = static_cast<std::size_t>(leg);
        if (leg == lift) continue;
        r.ball_centre_after_m[i] = r.stance.ball_centre_m[i] - r.shift_m;
        r.contact_after_m[i] = r.stance.contact_m[i] - r.shift_m;
      }
      if (shift.norm() == 0.0 && drop == 0.0) {
        r.reason = "already " + mm(r.margin_before_m) + " inside; no shift needed";
      } else {
        r.reason = "shift the body " + mm(shift.norm()) + " over the floor" +
                   (drop > 0.0 ? " and lower it " + mm(drop) : std::string()) + ": margin " +
                   mm(r.margin_before_m) + " -> " + mm(r.margin_after_m);
      }
      return r;
    }
  }
  r.status = ShiftStatus::joint_limit;
  r.reason = first_failure.empty() ? "no shift converged" : first_failure;
  return r;
}

PawChoice choose_reaching_paw(const RobotModel& model, const JointVector& joints,
                              const Eigen::Vector3d& target_m, double margin_m) {
  PawChoice choice;
  const Stance now = compute_stance(model, joints);
  const Leg legs[2] = {Leg::LF, Leg::RF};
  for (int k = 0; k < 2; ++k) {
    PawOption& o = choice.options[k];
    o.leg = legs[k];
    const std::size_t i = static_cast<std::size_t>(o.leg);
    o.distance_m = (now.contact_m[i] - target_m).norm();
    o.balance = shift_for_lift(model, joints, o.leg, margin_m);
    const std::string name(leg_name(o.leg));
    if (!o.balance.ok()) {
      o.reason = name + " cannot be lifted safely: " + o.balance.reason;
      continue;
    }
    // After the shift the floor target sits −shift away in the body frame.
    const Eigen::Vector3d ball_target =
        target_m + model.ball_radius_m() * o.balance.stance.floor.normal - o.balance.shift_m;
    o.reach =
        model.solve_leg(o.leg, ball_target, FootPoint::ball_centre, leg_angles(joints, o.leg));
    if (!o.reach.ok()) {
      o.reason = name + " cannot reach the target after a " + mm(o.balance.shift_m.norm()) +
                 " balance shift (" + std::string(ik_status_name(o.reach.status)) + ", misses by " +
                 mm(o.reach.residual_m) + ")";
      continue;
    }
    o.usable = true;
    o.reason = name + " reaches after a " + mm(o.balance.shift_m.norm()) +
               " balance shift; the target is " + mm(o.distance_m) + " from the paw";
  }
  const PawOption& l = choice.options[0];
  const PawOption& rgt = choice.options[1];
  if (l.usable && rgt.usable) {
    const bool left = l.distance_m <= rgt.distance_m;
    const PawOption& w = left ? l : rgt;
    const PawOption& other = left ? rgt : l;
    choice.chosen = w.leg;
    choice.reason = std::string(leg_name(w.leg)) + ": both paws can reach; it is " +
                    mm(other.distance_m - w.distance_m) + " closer (" + mm(w.distance_m) + " vs " +
                    mm(other.distance_m) + ")";
  } else if (l.usable || rgt.usable) {
    const PawOption& w = l.usable ? l : rgt;
    const PawOption& other = l.usable ? rgt : l;
    choice.chosen = w.leg;
    choice.reason = std::string(leg_name(w.leg)) + ": " + w.reason + "; not " +
                    std::string(leg_name(other.leg)) + ": " + other.reason;
  } else {
    choice.reason = "neither front paw: " + l.reason + "; " + rgt.reason;
  }
  return choice;
}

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
