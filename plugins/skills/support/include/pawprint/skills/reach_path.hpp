// SPDX-License-Identifier: Apache-2.0
// The one home of the reach path: the ball centre's straight segments lift → hover → lower that
// reach_paw executes and that locate_mark checks before it chooses a paw. Built once, here, so
// the check and the motion cannot disagree.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/leg_solver.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint::skills {

struct ReachPathRequest {
  LegAngles start_rad = LegAngles::Zero();  ///< the reaching leg's angles where the path starts
  Eigen::Vector3d floor_normal = Eigen::Vector3d::UnitZ();  ///< body frame, up
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();  ///< floor point for the contact, body frame
  double ball_radius_m = 0.0;
  double lift_m = 0.03;      ///< hover height of the ball above its start and the target
  double min_lift_m = 0.01;  ///< lift_m is lowered in 5 mm steps down to this if the limits need it
  double press_m = 0.002;    ///< the last waypoint is this far below the floor (firm contact)
  double check_step_m = 0.002;  ///< every segment is solved at points this far apart
};

struct ReachPath {
  /// Ball-centre waypoints after the start: lift, hover, lower (empty if no path).
  std::vector<Eigen::Vector3d> waypoints_m;
  std::vector<LegAngles> angles_rad;  ///< the solver's solution at each waypoint
  Eigen::Vector3d start_ball_m = Eigen::Vector3d::Zero();
  double lift_m = 0.0;  ///< the hover height used
  std::string failure;  ///< empty if ok; else which segment leaves the leg's reach and how
  bool ok() const { return failure.empty(); }
};

/// The floor normal (body frame, up) of the stance on the three feet other than `lifted`: the
/// plane the reaching paw lifts off and lands on.
Eigen::Vector3d standing_floor_normal(const RobotModel& model, const JointVector& joints,
                                      Leg lifted);

/// Names of the segments, in order: "lift", "hover", "lower".
const char* reach_segment_name(std::size_t segment);

/// The path for `request`, every segment solved along its length by `solver` (each point seeded
/// with the previous solution, as the executing skill does every tick). Tries the hover height
/// from lift_m down to min_lift_m; the failure names the segment that fails at the lowest height.
ReachPath plan_reach_path(const LegSolver& solver, const ReachPathRequest& request);

}  // namespace pawprint::skills
