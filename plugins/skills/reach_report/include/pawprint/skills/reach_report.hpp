// SPDX-License-Identifier: Apache-2.0
// The episode probe of the reach skills (locate_mark, reach_paw, and behaviours running them, such
// as behaviors/reach_mark.yaml): the chosen paw and the located target from their blackboard keys
// (pawprint/skills/skill_support.hpp), for the simulator's episode runner, which knows no keys.
#pragma once

#include <memory>

#include "pawprint/sim/episode.hpp"

namespace pawprint::skills {

class ReachReport final : public sim::EpisodeProbe {
 public:
  /// reach.leg, if the behaviour's blackboard has it.
  std::optional<Leg> chosen_leg(const Behavior& behavior) const override;
  /// mark.target_m (body frame), if the behaviour's blackboard has it.
  std::optional<Eigen::Vector3d> located_target(const Behavior& behavior) const override;
};

/// A shared ReachReport, for EpisodeOptions::probe.
std::shared_ptr<const sim::EpisodeProbe> reach_report();

}  // namespace pawprint::skills
