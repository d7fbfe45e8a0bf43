// SPDX-License-Identifier: Apache-2.0
// `pawprint eval`'s report: one JSON record per episode (spec and result), and the Markdown
// rendering of a completed report (statistics.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pawprint/sim/episode.hpp"
#include "pawprint/sim/eval/sampling.hpp"
#include "pawprint/skills/reach_zone.hpp"

namespace pawprint::sim {

/// One episode's record in a report: the spec (index, expected outcome, mark, variation), the
/// config, and the result (outcome, reason, paw, errors, fall, clamps, times, state visits).
/// With the config's `zone` and the result's front paws in the stance, a zone or near-miss mark's
/// kind, expected outcome and quarter are those judged in the stance (judge_in_stance), with
/// `drawn_as`, `stance_offset_m` and `zone_distance_m` beside them.
nlohmann::json episode_record(const EpisodeSpec& spec, const std::string& config,
                              const EpisodeResult& result, const SamplingZone* zone = nullptr);

/// The report (with by_config, statistics.hpp's complete_report) as Markdown.
std::string report_markdown(const nlohmann::json& report);

/// The colour of an episode's mark on the zone picture: green a success (zone mark, paw within
/// `success_mm`, no fall), blue a correct `unreachable` (near miss or far), orange a wrong
/// `unreachable` (a zone mark), red anything else (a miss, a claimed success that missed, ...).
std::array<std::uint8_t, 3> outcome_colour(const nlohmann::json& episode, double success_mm);
/// The markers of `config`'s episodes for draw_reach_zone: each mark moved from the world to the
/// zone's floor coordinates (− world_offset_m), coloured by outcome_colour.
std::vector<skills::ZoneMarker> outcome_markers(const nlohmann::json& report,
                                                const std::string& config,
                                                const Eigen::Vector2d& world_offset_m);

}  // namespace pawprint::sim
