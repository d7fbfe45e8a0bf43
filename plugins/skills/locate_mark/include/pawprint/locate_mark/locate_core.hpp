// SPDX-License-Identifier: Apache-2.0
// locate_mark's head aim, apart from the plugin so tests can call it directly. Its paw decision is
// skills::decide_paw (pawprint/skills/reach_zone.hpp), which head_sweep shares.
#pragma once

#include <Eigen/Core>

#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint::locate_mark {

/// Head tilt and pan (nod fixed at `nod_rad`) that put `target_m` (body frame) on the camera's
/// optical axis, within the head's joint limits (the closest the limits allow). Gauss–Newton on
/// the head-chain kinematics, starting from `start`. (skills::look_at, which the zone uses.)
HeadAngles look_at(const RobotModel& model, const Eigen::Vector3d& target_m,
                   const HeadAngles& start, double nod_rad);

}  // namespace pawprint::locate_mark
