// SPDX-License-Identifier: Apache-2.0
// The decision of locate_mark, apart from the plugin so tests can call it directly: given the
// averaged floor target, which front paw reaches it: skills::check_paw_reach (reach_zone.hpp, the
// one home of that test, which the reach zone uses too): balance shift exists, exact IK ok after
// it, and the configured reach instance of that leg solves the whole path reach_paw will take.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "pawprint/core/behavior.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/skills/reach_path.hpp"

namespace pawprint::locate_mark {

struct PawDecision {
  std::optional<Leg> leg;  ///< null: unreachable
  std::string solver;      ///< the reach instance of that leg (config name)
  std::string reason;
};

/// The nearest front paw for which skills::check_paw_reach holds: it can be lifted with a balance
/// shift of `margin_m`, and its whole reach path after that shift (skills::plan_reach_path, the
/// one reach_paw executes: `path` gives its lift and press; start, normal and target are filled in
/// here) is solvable by the configured reach instance; otherwise the other paw; otherwise none,
/// with the reason (naming the failing path segment). `stages` supplies the reach instances
/// (e.g. left_front, right_front); a leg without one cannot be chosen. `shifted_for`: the weight is
/// already shifted for lifting this paw (re-locating after shift_weight): only it is considered,
/// with no further shift, its path checked from `joints`.
PawDecision decide_paw(const RobotModel& model, const StageAccess& stages,
                       const JointVector& joints, const Eigen::Vector3d& target_m, double margin_m,
                       const skills::ReachPathRequest& path = {}, const Leg* shifted_for = nullptr);

/// Head tilt and pan (nod fixed at `nod_rad`) that put `target_m` (body frame) on the camera's
/// optical axis, within the head's joint limits (the closest the limits allow). Gauss–Newton on
/// the head-chain kinematics, starting from `start`. (skills::look_at, which the zone uses.)
HeadAngles look_at(const RobotModel& model, const Eigen::Vector3d& target_m,
                   const HeadAngles& start, double nod_rad);

}  // namespace pawprint::locate_mark
