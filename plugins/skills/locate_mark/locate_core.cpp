// SPDX-License-Identifier: Apache-2.0
#include "pawprint/locate_mark/locate_core.hpp"

#include <array>
#include <string>
#include <utility>

#include "pawprint/kinematics/stance.hpp"
#include "pawprint/skills/reach_zone.hpp"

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
    std::string solver_name;
    const LegSolver* solver = find_solver(leg, solver_name);
    if (solver == nullptr) {
      out.reason = name + ": the config has no reach instance for " + name;
      return out;
    }
    const skills::PawReach r = skills::check_paw_reach(model, *solver, joints, leg, target_m,
                                                       margin_m, path, true, solver_name);
    out.reason = r.reason;
    if (!r.ok) return out;
    out.leg = leg;
    out.solver = solver_name;
    return out;
  }
  // Candidates nearer first (contact now to the target); each must pass check_paw_reach with its
  // reach instance: the balance shift, the exact IK after it, the whole reach path.
  const Stance now = compute_stance(model, joints);
  std::array<Leg, 2> order{Leg::LF, Leg::RF};
  const auto distance = [&](Leg leg) {
    return (now.contact_m[static_cast<std::size_t>(leg)] - target_m).norm();
  };
  if (distance(Leg::RF) < distance(Leg::LF)) std::swap(order[0], order[1]);
  std::string why_not;
  for (const Leg leg : order) {
    const std::string name(leg_name(leg));
    const auto reject = [&](const std::string& why) {
      why_not += (why_not.empty() ? "" : "; ") + why;
    };
    std::string solver_name;
    const LegSolver* solver = find_solver(leg, solver_name);
    if (solver == nullptr) {
      reject(name + ": the config has no reach instance for " + name +
             " (add one under pipeline.reach)");
      continue;
    }
    const skills::PawReach r = skills::check_paw_reach(model, *solver, joints, leg, target_m,
                                                       margin_m, path, false, solver_name);
    if (!r.ok) {
      reject(r.reason);
      continue;
    }
    out.leg = leg;
    out.solver = solver_name;
    out.reason = r.reason;
    if (!why_not.empty()) out.reason += "; not the nearer paw: " + why_not;
    return out;
  }
  out.reason = "neither front paw: " + why_not;
  return out;
}

HeadAngles look_at(const RobotModel& model, const Eigen::Vector3d& target_m,
                   const HeadAngles& start, double nod_rad) {
  return skills::look_at(model, target_m, start, nod_rad);
}

}  // namespace pawprint::locate_mark
