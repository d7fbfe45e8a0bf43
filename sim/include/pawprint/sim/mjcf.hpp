// SPDX-License-Identifier: Apache-2.0
// The MuJoCo model of the ERS-7 in a World as MJCF text, generated from the robot description
// (RobotModel), so every geometric number comes from configs/robots/*.yaml. Plain string work: no
// MuJoCo here (the Simulator compiles the text), so it is testable without it.
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pawprint/sim/options.hpp"
#include "pawprint/sim/world.hpp"

namespace pawprint {
class RobotModel;
}

namespace pawprint::sim {

/// A mark is a thin patch lying on the floor; thin enough that a paw on it is "on the floor".
constexpr double kMarkThickness_m = 0.001;

/// The model of `model`'s robot with its trunk at `trunk_pos`, `trunk_quat` (world) in `world`:
/// floor, lighting, marks (mocap bodies "mark_<name>"), distractors, the robot's joints and
/// position servos, and the offscreen buffer for the head camera and third-person views.
std::string build_mjcf(const RobotModel& model, const World& world, const SimOptions& options,
                       const Eigen::Vector3d& trunk_pos, const Eigen::Quaterniond& trunk_quat);

}  // namespace pawprint::sim
