// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the kinematics tests: random joint sets (the shipped ERS-7 description is
// robot_fixture.hpp).
#pragma once

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "pawprint/kinematics/robot_model.hpp"
#include "robot_fixture.hpp"

namespace pawprint::test {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;

inline LegAngles random_leg_angles(const RobotModel& model, Leg leg, std::mt19937& rng) {
  LegAngles q;
  for (int k = 0; k < 3; ++k) {
    const JointLimits& l = model.leg(leg).joints[k].limits;
    q[k] = std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
  }
  return q;
}

inline HeadAngles random_head(const RobotModel& model, std::mt19937& rng) {
  auto u = [&](int k) {
    const JointLimits& l = model.head().joints[k].limits;
    return std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
  };
  HeadAngles h;
  h.tilt_rad = u(0);
  h.pan_rad = u(1);
  h.nod_rad = u(2);
  return h;
}

inline Eigen::Vector3d mm(double x, double y, double z) { return Eigen::Vector3d(x, y, z) * kMm; }

}  // namespace pawprint::test
