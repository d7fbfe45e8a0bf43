// SPDX-License-Identifier: Apache-2.0
#include "locate_core.hpp"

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
      out.reason = "reach instance '" + name + "' cannot reach the target: " +
                   std::string(ik_status_name(r.status));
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

}  // namespace pawprint::skills
