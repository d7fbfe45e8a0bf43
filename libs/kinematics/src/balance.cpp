// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "length_text.hpp"
#include "pawprint/core/enum_names.hpp"
#include "pawprint/kinematics/polygon.hpp"

namespace pawprint {
namespace {

std::vector<Eigen::Vector2d> triangle_of(const FloorFrame& f, const Stance& s, Leg lifted) {
  std::vector<Eigen::Vector2d> pts;
  for (const Leg leg : kAllLegs) {
    if (leg != lifted) pts.push_back(f.to_2d(s.contact_m[static_cast<std::size_t>(leg)]));
  }
  return convex_hull(pts);
}

constexpr EnumName<ShiftStatus> kShiftStatusNames[] = {
    {ShiftStatus::ok, "ok"},
    {ShiftStatus::margin_too_large, "margin_too_large"},
    {ShiftStatus::joint_limit, "joint_limit"}};

}  // namespace

std::string_view shift_status_name(ShiftStatus status) {
  return enum_name(kShiftStatusNames, status);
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
  std::vector<Eigen::Vector2d> goals{closest_point_in_polygon(inset, p0)};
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

}  // namespace pawprint
