// SPDX-License-Identifier: Apache-2.0
// Getting from one posture to another without dragging planted feet across the floor
// (go_to_posture's `transition: planted`), and the check of how far the feet would slide if the
// joints were simply interpolated (`transition: joints`).
//
// The world here is the floor under the robot when the transition starts: origin below the body
// origin, x the body's x projected onto the floor, z up (stance.hpp's floor frame). The body's
// heading over the floor never changes. ANCHOR: the body's final pose over the floor is chosen so
// that the mean of the two front paw contacts does not move (the reach behaviour and its
// evaluation place marks relative to where the front paws stand, so they rely on it). Each foot's
// target point on the floor follows from that; a foot whose target is within `planted_tolerance_m`
// of where it stands is planted for the whole move (its small offset is absorbed in the last body
// move), every other foot takes a step.
//
// The plan is a list of phases, each a straight line in the world: the body pose (position and
// attitude, attitude by slerp) from one pose to another and each ball centre from one world
// point to another; the joints at any point of a phase are the exact IK of every leg (seeded
// with the previous solution). Phases, in order:
//   1. body to the step pose (all feet planted),
//   2. per stepping foot: shift the weight off it (shift_for_lift), lift → carry → place
//      (plan_reach_path with the leg's exact IK; press 0), shift back,
//   3. body to the target pose (all feet planted): the last point is the target posture.
// The step pose is the target pose, or if the steps cannot be made there, a pose part of the way
// (tried in order: 1, 3/4, 1/2, 1/4, 0 of the way from the start); the first with every phase
// inside the limits along its whole length is used. MULTI-STEP: if no step pose works (a foot
// must move too far for one step), the move is split into k = 2..max_stages stages: stage j
// makes phases 1-2 at a body pose between the poses (j-1)/k and j/k of start → target (body
// height, pitch and position interpolated; tried at 1, 3/4, 1/2, 1/4, 0 of that interval), each
// stepping foot stepping to the point j/k of its floor way; phase 3 follows the last stage. The
// smallest k whose whole plan checks is used (k = 1 is the single-step plan). The target pose first
// because a planted foot creeps a little while its shank turns under load (the ball tends to roll):
// the less the body moves after a foot is placed, the better it stays there.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pawprint/core/leg_solver.hpp"
#include "pawprint/kinematics/motion.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint::skills {

/// A LegSolver on the robot model's exact IK (model.solve_leg), for legs that have no reach
/// instance in the config (the hind legs): plan_reach_path works for any leg with it. Not a
/// configured plugin: it is never registered and needs no configure().
class ModelLegSolver final : public LegSolver {
 public:
  ModelLegSolver(const RobotModel& model, Leg leg) : model_(&model), leg_(leg) {}
  Leg leg() const override { return leg_; }
  IkResult solve(const Eigen::Vector3d& target_m, FootPoint point,
                 const LegAngles& current_rad) const override {
    return model_->solve_leg(leg_, target_m, point, current_rad);
  }
  Eigen::Vector3d forward(const LegAngles& angles_rad, FootPoint point) const override {
    return model_->foot_point(leg_, angles_rad, point);
  }

 protected:
  void on_configure(const ParamSet&) override {}

 private:
  const RobotModel* model_;
  Leg leg_;
};

/// Feet (ball bottoms) closer to the floor than this count as on it (clearance, stance.hpp).
inline constexpr double kOnFloorClearanceM = 0.001;

// --- How far feet slide under a joint interpolation -------------------------------------------

/// Per Leg: how far the contact point moves over the floor (path length, summed only while the
/// foot is on the floor) when the joints go straight from `from` to `to` (joint space, `samples`
/// points), with the body placed over the floor by the anchor above (the front paws' mean contact
/// stays put, heading fixed).
std::array<double, 4> joint_path_slides(const RobotModel& model, const JointVector& from,
                                        const JointVector& to, int samples = 100);

/// "LH 52.3 mm, RH 52.3 mm" for the feet that slide more than `tolerance_m`; empty if none.
std::string describe_slides(const std::array<double, 4>& slides_m, double tolerance_m);

// --- The planted-feet transition ----------------------------------------------------------------

struct TransitionOptions {
  double planted_tolerance_m = 0.003;  ///< a foot whose target is this close stays planted
  double margin_m = 0.015;             ///< COM margin in the three-foot triangle for a step
  double max_lower_m = 0.04;           ///< shift_for_lift may lower the body this much
  double lift_m = 0.02;                ///< step height of the ball (lowered to min_lift_m)
  double min_lift_m = 0.01;
  double check_step_m = 0.002;  ///< every phase is checked at points this far apart (and 0.02 rad)
  int max_stages = 6;           ///< a long foot move is split into at most this many steps
};

/// One foot: where it stands and where it must stand (world floor, contact points).
struct FootTarget {
  Leg leg = Leg::LF;
  Eigen::Vector3d from_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_m = Eigen::Vector3d::Zero();
  double distance_m = 0.0;  ///< horizontal
  bool steps = false;
};

/// A straight line of the body pose and of the four ball centres in the world.
struct TransitionPhase {
  std::string label;  ///< "body to the step pose", "shift off LH", "lift LH", ...
  Eigen::Isometry3d body_from = Eigen::Isometry3d::Identity();  ///< world_from_body
  Eigen::Isometry3d body_to = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector3d, 4> balls_from;  ///< world ball centres, by Leg
  std::array<Eigen::Vector3d, 4> balls_to;
  JointVector joints_from{};  ///< the solution at the start and at the end
  JointVector joints_to{};
  bool moves_body = false;  ///< false: one foot moves, the body stands still
};

struct PostureTransition {
  std::string failure;  ///< empty if the plan is ok; else why no plan works
  std::array<FootTarget, 4> feet;
  std::vector<TransitionPhase> phases;
  Eigen::Isometry3d body_start = Eigen::Isometry3d::Identity();   ///< world_from_body
  Eigen::Isometry3d body_target = Eigen::Isometry3d::Identity();  ///< with the anchor
  int stages = 1;  ///< k: each stepping foot steps k times, 1/k of its way each (1: one step)
  double step_pose_fraction = 0.0;       ///< where along start → target the (last) steps are made
  std::array<double, 4> min_margin_m{};  ///< per Leg stepped: least COM margin after a shift
  bool ok() const { return failure.empty(); }
  /// The joints at fraction `s` (0..1) of `phase`, every leg solved by the exact IK seeded with
  /// `seed` (a leg whose IK fails keeps its seed angles). Non-leg joints from joints_to.
  JointVector joints_at(const RobotModel& model, std::size_t phase, double s,
                        const JointVector& seed) const;
  /// "steps LH 54.0 mm, RH 54.0 mm (planted: LF 0.4 mm, RF 0.4 mm)" or "no step (planted: ...)".
  std::string summary() const;
};

/// world_from_body of a stance: the floor frame of the stance's floor plane (stance.hpp) as the
/// world, i.e. the body origin straight above the world origin, heading along world x.
Eigen::Isometry3d world_from_body(const RobotModel& model, const JointVector& joints);

/// The plan from `from` to `to` (both with four feet on one plane). Only the leg joints are
/// planned; non-leg joints of the phases are those of `to`.
PostureTransition plan_posture_transition(const RobotModel& model, const JointVector& from,
                                          const JointVector& to,
                                          const TransitionOptions& options = {});

}  // namespace pawprint::skills
