// SPDX-License-Identifier: Apache-2.0
// A tucked reach stance built with the exact IK (the kind issue 14 searches for): body 0.085 m
// above the floor, pitched 0.15 rad nose down, hind paw contacts 2 cm behind the body origin,
// front paw contacts where reach_crouch has them (floor coordinates: along the floor from below
// the body origin). Left and right are mirror images, so one set of angles per leg pair.
#pragma once

#include <cmath>
#include <stdexcept>

#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint::test {

struct TuckedStance {
  JointVector joints{};
  LegAngles front = LegAngles::Zero();  ///< LF (= RF)
  LegAngles hind = LegAngles::Zero();   ///< LH (= RH)
};

inline TuckedStance tucked_stance(const RobotModel& model, double height_m = 0.085,
                                  double pitch_rad = 0.15, double hind_behind_m = 0.02) {
  const JointVector crouch = model.posture("reach_crouch");
  const Stance crouch_stance = compute_stance(model, crouch);
  const FloorFrame crouch_floor = floor_frame(crouch_stance.floor);
  // The new body frame over the floor: normal (−sin p, 0, cos p), e1 (cos p, 0, sin p), e2 = y.
  const Eigen::Vector3d n(-std::sin(pitch_rad), 0.0, std::cos(pitch_rad));
  const Eigen::Vector3d e1(std::cos(pitch_rad), 0.0, std::sin(pitch_rad));
  const Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d origin = -height_m * n;
  TuckedStance out;
  out.joints = crouch;
  for (Leg leg : kAllLegs) {
    const Eigen::Vector2d at_crouch =
        crouch_floor.to_2d(crouch_stance.contact_m[static_cast<std::size_t>(leg)]);
    const double along = is_front(leg) ? at_crouch.x() : -hind_behind_m;
    const Eigen::Vector3d contact = origin + along * e1 + at_crouch.y() * e2;
    const IkResult r = model.solve_leg(leg, contact + model.ball_radius_m() * n,
                                       FootPoint::ball_centre, leg_angles(crouch, leg));
    if (!r.ok()) throw std::runtime_error("tucked stance: a leg cannot reach its floor point");
    set_leg_angles(out.joints, leg, r.angles_rad);
  }
  out.front = leg_angles(out.joints, Leg::LF);
  out.hind = leg_angles(out.joints, Leg::LH);
  return out;
}

}  // namespace pawprint::test
