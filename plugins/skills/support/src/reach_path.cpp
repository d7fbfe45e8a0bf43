// SPDX-License-Identifier: Apache-2.0
#include "pawprint/skills/reach_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pawprint/kinematics/stance.hpp"

namespace pawprint::skills {

const char* reach_segment_name(std::size_t segment) {
  static const char* const kNames[] = {"lift", "hover", "lower"};
  return segment < 3 ? kNames[segment] : "?";
}

Eigen::Vector3d standing_floor_normal(const RobotModel& model, const JointVector& joints,
                                      Leg lifted) {
  std::array<bool, 4> on_floor{true, true, true, true};
  on_floor[static_cast<std::size_t>(lifted)] = false;
  return compute_stance(model, joints, on_floor).floor.normal;
}

namespace {

/// Solves `from` → `to` at points at most `step_m` apart, seeded along the way; the solution at
/// `to`, or the status of the first point that fails.
IkResult solve_segment(const LegSolver& solver, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& to, const LegAngles& seed, double step_m) {
  const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / step_m)));
  IkResult r;
  r.status = IkStatus::ok;
  r.angles_rad = seed;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    r = solver.solve(from + s * (to - from), FootPoint::ball_centre, r.angles_rad);
    if (!r.ok()) return r;
  }
  return r;
}

ReachPath try_height(const LegSolver& solver, const ReachPathRequest& q, double h) {
  ReachPath p;
  p.lift_m = h;
  p.start_ball_m = solver.forward(q.start_rad, FootPoint::ball_centre);
  const Eigen::Vector3d& n = q.floor_normal;
  const Eigen::Vector3d ball = q.target_m + q.ball_radius_m * n;
  p.waypoints_m = {p.start_ball_m + h * n, ball + h * n, ball - q.press_m * n};
  Eigen::Vector3d from = p.start_ball_m;
  LegAngles seed = q.start_rad;
  for (std::size_t i = 0; i < p.waypoints_m.size(); ++i) {
    const IkResult r = solve_segment(solver, from, p.waypoints_m[i], seed, q.check_step_m);
    if (!r.ok()) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "the %s segment leaves the leg's reach (%s) with the paw %.0f mm up",
                    reach_segment_name(i), std::string(ik_status_name(r.status)).c_str(), h * 1e3);
      p.failure = buf;
      p.waypoints_m.clear();
      p.angles_rad.clear();
      return p;
    }
    p.angles_rad.push_back(r.angles_rad);
    seed = r.angles_rad;
    from = p.waypoints_m[i];
  }
  return p;
}

}  // namespace

ReachPath plan_reach_path(const LegSolver& solver, const ReachPathRequest& request) {
  for (double h = request.lift_m;; h -= 0.005) {
    ReachPath p = try_height(solver, request, h);
    if (p.ok() || h - 0.005 < request.min_lift_m - 1e-9) return p;
  }
}

}  // namespace pawprint::skills
