// SPDX-License-Identifier: Apache-2.0
#include "pawprint/skills/reach_report.hpp"

#include "pawprint/skills/skill_support.hpp"

namespace pawprint::skills {

std::optional<Leg> ReachReport::chosen_leg(const Behavior& behavior) const {
  if (const Blackboard* bb = behavior.blackboard()) {
    if (const Leg* leg = bb->find(skills::key::kLeg)) return *leg;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> ReachReport::located_target(const Behavior& behavior) const {
  if (const Blackboard* bb = behavior.blackboard()) {
    if (const auto* target = bb->find(skills::key::kTarget)) return *target;
  }
  return std::nullopt;
}

std::shared_ptr<const sim::EpisodeProbe> reach_report() {
  static const auto probe = std::make_shared<const ReachReport>();
  return probe;
}

}  // namespace pawprint::skills
