// SPDX-License-Identifier: Apache-2.0
#include "pawprint/locate_mark/locate_core.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "pawprint/kinematics/paw_choice.hpp"
#include "pawprint/skills/reach_path.hpp"

namespace pawprint::locate_mark {

PawDecision decide_paw(const RobotModel& model, const StageAccess& stages,
                       const JointVector& joints, const Eigen::Vector3d& target_m, double margin_m,
                       const skills::ReachPathRequest& path, const Leg* shifted_for) {
  PawDecision out;
  const auto find_solver = [&](Leg leg, std::string& name) -> const LegSolver* {
    for (const std::string& n : stages.leg_solver_names()) {
      const LegSolver* s = stages.leg_solver(n);
      if (s != nullptr && s->leg() == leg) {
        name = n;
        return s;
      }
    }
    return nullptr;
  };
  if (shifted_for != nullptr) {
    // Re-locating after the weight shift for this paw: no new shift, the path from here.
    const Leg leg = *shifted_for;
    const std::string name(leg_name(leg));
    const LegSolver* solver = find_solver(leg, out.solver);
    if (solver == nullptr) {
      out.reason = name + ": the config has no reach instance for " + name;
      return out;
    }
    skills::ReachPathRequest r = path;
    r.start_rad = leg_angles(joints, leg);
    r.floor_normal = skills::standing_floor_normal(model, joints, leg);
    r.target_m = target_m;
    r.ball_radius_m = model.ball_radius_m();
    const skills::ReachPath p = skills::plan_reach_path(*solver, r);
    if (!p.ok()) {
      out.reason =
          name + " (weight already shifted): reach instance '" + out.solver + "': " + p.failure;
      out.solver.clear();
      return out;
    }
    out.leg = leg;
    out.reason = name + " (weight already shifted): whole path checked";
    return out;
  }
  const PawChoice choice = choose_reaching_paw(model, joints, target_m, margin_m);
  // Candidates nearer first; a candidate must pass the whole reach path with its reach instance.
  std::array<const PawOption*, 2> order{&choice.options[0], &choice.options[1]};
  if (order[1]->distance_m < order[0]->distance_m) std::swap(order[0], order[1]);
  std::string why_not;
  for (const PawOption* o : order) {
    const std::string name(leg_name(o->leg));
    const auto reject = [&](const std::string& why) {
      why_not += (why_not.empty() ? "" : "; ") + why;
    };
    if (!o->usable) {
      reject(o->reason);
      continue;
    }
    std::string solver_name;
    const LegSolver* solver = find_solver(o->leg, solver_name);
    if (solver == nullptr) {
      reject(name + ": the config has no reach instance for " + name +
             " (add one under pipeline.reach)");
      continue;
    }
    // Where reach_paw starts: after shift_weight, which moves every foot (the reaching one too)
    // by −shift in the body frame; the floor target moves with them.
    const Eigen::Vector3d ball_now =
        model.foot_point(o->leg, leg_angles(joints, o->leg), FootPoint::ball_centre);
    const IkResult start = solver->solve(ball_now - o->balance.shift_m, FootPoint::ball_centre,
                                         leg_angles(joints, o->leg));
    if (!start.ok()) {
      reject(name + ": reach instance '" + solver_name + "' cannot follow the balance shift (" +
             std::string(ik_status_name(start.status)) + ")");
      continue;
    }
    JointVector after = o->balance.joints_after;
    set_leg_angles(after, o->leg, start.angles_rad);
    skills::ReachPathRequest r = path;
    r.start_rad = start.angles_rad;
    r.floor_normal = skills::standing_floor_normal(model, after, o->leg);
    r.target_m = target_m - o->balance.shift_m;
    r.ball_radius_m = model.ball_radius_m();
    const skills::ReachPath p = skills::plan_reach_path(*solver, r);
    if (!p.ok()) {
      reject(name + ": reach instance '" + solver_name + "': " + p.failure);
      continue;
    }
    out.leg = o->leg;
    out.solver = solver_name;
    out.reason = o->reason + " (whole path checked)";
    if (!why_not.empty()) out.reason += "; not the nearer paw: " + why_not;
    return out;
  }
  out.reason = "neither front paw: " + why_not;
  return out;
}

HeadAngles look_at(const RobotModel& model, const Eigen::Vector3d& target_m,
                   const HeadAngles& start, double nod_rad) {
  const JointLimits& tilt_limits = model.limits(JointId::head_tilt);
  const JointLimits& pan_limits = model.limits(JointId::head_pan);
  // Normalised image coordinates of the target (x right, y down over the optical axis).
  const auto error = [&](double tilt, double pan) {
    const CameraPose c = model.camera_pose(HeadAngles{tilt, pan, nod_rad});
    const Eigen::Vector3d q = c.axes.transpose() * (target_m - c.position_m);
    const double z = std::max(q.z(), 1e-3);  // behind the camera: push it forward
    return Eigen::Vector2d(q.x() / z, q.y() / z);
  };
  double tilt = tilt_limits.clamp(start.tilt_rad);
  double pan = pan_limits.clamp(start.pan_rad);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d e = error(tilt, pan);
    if (e.norm() < 1e-6) break;
    const double h = 1e-5;
    Eigen::Matrix2d j;
    j.col(0) = (error(tilt + h, pan) - e) / h;
    j.col(1) = (error(tilt, pan + h) - e) / h;
    if (std::fabs(j.determinant()) < 1e-12) break;
    const Eigen::Vector2d step = j.inverse() * e;
    tilt = tilt_limits.clamp(tilt - std::clamp(step.x(), -0.3, 0.3));
    pan = pan_limits.clamp(pan - std::clamp(step.y(), -0.3, 0.3));
  }
  return {tilt, pan, nod_rad};
}

}  // namespace pawprint::locate_mark
