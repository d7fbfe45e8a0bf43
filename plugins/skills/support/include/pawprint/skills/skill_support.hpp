// SPDX-License-Identifier: Apache-2.0
// What the skill plugins (plugins/skills/*) share: the blackboard keys of the reach_mark
// behaviour and the "commanded posture" that lets one skill continue smoothly where the previous
// one stopped. Skills start from the last *commanded* joints, not the measured ones: a loaded
// servo sags a little, and starting from the sag would make every state change jerk.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/skill.hpp"
#include "pawprint/kinematics/motion.hpp"
#include "pawprint/skills/reach_path.hpp"

namespace pawprint::skills {

/// Blackboard keys (writer → readers). Each skill declares which it reads and writes in its
/// static ports() (`pawprint schema SKILL`).
namespace key {
/// The joints last commanded by any skill; every skill → every skill.
inline const Key<JointVector> kCommanded{"joints.commanded"};
/// The located mark's floor point, body frame at locate time; locate_mark → reach_paw.
inline const Key<Eigen::Vector3d> kTarget{"mark.target_m"};
/// The spread of the located frames averaged into mark.target_m (target_spread_m: RMS distance
/// along the floor of each frame's point from their mean, metres); locate_mark → reach_paw, which
/// counts it in the uncertainty of its own success check.
inline const Key<double> kTargetSpread{"mark.target_spread_m"};
/// The four paw contact points (body frame, measured joints) when the mark was located:
/// reach_paw re-anchors the target to the standing feet with them.
inline const Key<std::array<Eigen::Vector3d, 4>> kFeetAtLocate{"mark.feet_m"};
/// How far a re-location (locate_mark with keep_paw) moved the mark from the previous location
/// re-anchored to the standing feet (metres along the floor; 0 after a first location). Two
/// looks at one mark that disagree by more than the mapping's error mean one of them is wrong
/// (e.g. a ball rolled over part of the mark), so reach_paw adds it to the location's
/// uncertainty; locate_mark → reach_paw.
inline const Key<double> kRelocateChange{"mark.relocate_change_m"};
/// The candidate the search chose (head_sweep: the reachable one nearest a front paw, else the
/// nearest one), its floor point in the body frame; head_sweep → locate_mark, which locates that
/// one and no other.
inline const Key<Eigen::Vector3d> kSearchAim{"search.aim_m"};
/// Whether the search judged its choice reachable by a front paw (skills::decide_paw); head_sweep
/// → locate_mark. A reachable choice locate never sees whole is handed back to the search (lost,
/// ruled out): the sweep may have stopped at it early, or passed a reachable mark for it. An
/// unreachable one was the nearest of a full sweep with nothing reachable: `unreachable` stands.
inline const Key<bool> kSearchAimReachable{"search.aim_reachable"};
/// Candidates the search chose that locate_mark then lost (nothing within its aim radius that
/// the floor check keeps as the mark: e.g. a larger red patch glimpsed partly in the sweep and
/// rejected once seen whole), floor points in the body frame; locate_mark → head_sweep, which
/// does not choose a candidate near one again in this behaviour run.
inline const Key<std::vector<Eigen::Vector3d>> kRuledOut{"search.ruled_out_m"};
/// The mark's pixel in the last frame it was seen; head_sweep, locate_mark.
inline const Key<Eigen::Vector2d> kPixel{"mark.pixel"};
/// The paw that reaches; locate_mark → shift_weight, reach_paw.
inline const Key<Leg> kLeg{"reach.leg"};
/// The reach instance (config name) that solves for that leg; locate_mark → reach_paw.
inline const Key<std::string> kSolver{"reach.solver"};
/// Why this paw (or why none); locate_mark.
inline const Key<std::string> kChoiceReason{"reach.reason"};
/// The reach path locate_mark checked for that paw: its lift_m, min_lift_m, press_m and
/// check_step_m are the path reach_paw executes (reach_paw fills in the start, floor normal and
/// target); locate_mark → reach_paw.
inline const Key<ReachPathRequest> kPath{"reach.path"};
/// The planned body shift (body axes); shift_weight.
inline const Key<Eigen::Vector3d> kShift{"balance.shift_m"};
/// The planned COM margin in the three-foot triangle after the shift; shift_weight.
inline const Key<double> kMargin{"balance.margin_m"};
}  // namespace key

/// The joints last commanded (blackboard), or the measured ones if no skill has commanded yet.
JointVector commanded_joints(const SkillTick& t);

/// Commands the masked joints of `q` on behalf of `producer`, rate-limited against the last
/// commanded joints (limit_rate), and records the result as the commanded posture. Returns what
/// was sent.
JointVector send_joints(SkillTick& t, const RobotModel& model, const JointVector& q,
                        const JointMask& mask, double speed_cap_rad_s, const std::string& producer);

/// The four paw contact points (body frame) of a joint vector.
std::array<Eigen::Vector3d, 4> paw_contacts(const RobotModel& model, const JointVector& joints);

/// A floor point located when the feet stood at `feet_then` (body frame), carried along with the
/// three feet other than `lifted` (which stay put on the floor) to where the body is now
/// (`feet_now`): the point plus their centroid's move. reach_paw re-anchors the mark with it.
Eigen::Vector3d reanchor_to_standing_feet(const Eigen::Vector3d& point_then,
                                          const std::array<Eigen::Vector3d, 4>& feet_then,
                                          const std::array<Eigen::Vector3d, 4>& feet_now,
                                          Leg lifted);

/// Where a detection lies on the floor (body frame): the floor check's outline centroid if it has
/// one, else where the ray through its centre meets the floor of `view` (the robot description's
/// camera; the frame's view: measured joints, the frame's head angles); nullopt above the
/// horizon. Good to millimetres, for telling candidates apart (head_sweep, locate_mark), not for
/// locating.
std::optional<Eigen::Vector3d> detection_floor_point(const RobotModel& model,
                                                     const ViewGeometry& view, const Detection& d);

/// The spread of located floor points: RMS of their distances from their mean in the body x-y
/// plane (the floor, up to the body's small pitch). 0 for fewer than two points.
double target_spread_m(const std::vector<Eigen::Vector3d>& points);

/// The robot model from a skill's context; throws PluginError naming the skill if the config
/// has no robot description.
const RobotModel& robot_of(const Plugin& skill);

}  // namespace pawprint::skills
