// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/paw_choice.hpp"

#include <string>

#include "length_text.hpp"

namespace pawprint {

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

}  // namespace pawprint
