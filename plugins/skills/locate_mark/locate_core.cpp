// SPDX-License-Identifier: Apache-2.0
#include "locate_core.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "pawprint/kinematics/stance.hpp"

namespace pawprint::skills {

PawDecision decide_paw(const RobotModel& model, const StageAccess& stages,
                       const JointVector& joints, const Eigen::Vector3d& target_m,
                       double margin_m) {
  PawDecision out;
  const PawChoice choice = choose_reaching_paw(model, joints, target_m, margin_m);
  if (!choice.chosen) {
    out.reason = choice.reason;
    return out;
  }
  const Leg leg = *choice.chosen;
  const PawOption& option = choice.options[leg == Leg::LF ? 0 : 1];
  for (const std::string& name : stages.leg_solver_names()) {
    const LegSolver* solver = stages.leg_solver(name);
    if (solver == nullptr || solver->leg() != leg) continue;
    // The configured solver must agree: ball centre over the target after the balance shift.
    const Eigen::Vector3d ball = target_m +
                                 model.ball_radius_m() * option.balance.stance.floor.normal -
                                 option.balance.shift_m;
    const IkResult r = solver->solve(ball, FootPoint::ball_centre, leg_angles(joints, leg));
    if (!r.ok()) {
      out.reason = "reach instance '" + name +
                   "' cannot reach the target: " + std::string(ik_status_name(r.status));
      return out;
    }
    out.leg = leg;
    out.solver = name;
    out.reason = choice.reason;
    return out;
  }
  out.reason = choice.reason + "; but the config has no reach instance for " +
               std::string(leg_name(leg)) + " (add one under pipeline.reach)";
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

}  // namespace pawprint::skills
