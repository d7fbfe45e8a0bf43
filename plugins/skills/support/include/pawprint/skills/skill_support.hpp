// SPDX-License-Identifier: Apache-2.0
// What the skill plugins (plugins/skills/*) share: the blackboard keys of the reach_mark
// behaviour and the "commanded posture" that lets one skill continue smoothly where the previous
// one stopped. Skills start from the last *commanded* joints, not the measured ones: a loaded
// servo sags a little, and starting from the sag would make every state change jerk.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "pawprint/core/skill.hpp"
#include "pawprint/kinematics/motion.hpp"

namespace pawprint::skills {

/// Blackboard keys (type in brackets; writer → readers).
namespace key {
/// [JointVector] the joints last commanded by any skill; every skill → every skill.
inline const std::string kCommanded = "joints.commanded";
/// [Eigen::Vector3d] the located mark's floor point, body frame at locate time; locate_mark →
/// reach_paw.
inline const std::string kTarget = "mark.target_m";
/// [std::array<Eigen::Vector3d, 4>] the four paw contact points (body frame, measured joints)
/// when the mark was located: reach_paw re-anchors the target to the standing feet with them.
inline const std::string kFeetAtLocate = "mark.feet_m";
/// [Eigen::Vector2d] the mark's pixel in the last frame it was seen; head_sweep, locate_mark.
inline const std::string kPixel = "mark.pixel";
/// [Leg] the paw that reaches; locate_mark → shift_weight, reach_paw.
inline const std::string kLeg = "reach.leg";
/// [std::string] the reach instance (config name) that solves for that leg; locate_mark.
inline const std::string kSolver = "reach.solver";
/// [std::string] why this paw (or why none); locate_mark.
inline const std::string kChoiceReason = "reach.reason";
/// [Eigen::Vector3d] the planned body shift (body axes); shift_weight.
inline const std::string kShift = "balance.shift_m";
/// [double] the planned COM margin in the three-foot triangle after the shift; shift_weight.
inline const std::string kMargin = "balance.margin_m";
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

/// The robot model from a skill's context; throws PluginError naming the skill if the config
/// has no robot description.
const RobotModel& robot_of(const Plugin& skill);

}  // namespace pawprint::skills
