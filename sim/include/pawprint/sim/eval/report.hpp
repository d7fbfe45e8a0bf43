// SPDX-License-Identifier: Apache-2.0
// `pawprint eval`'s report: one JSON record per episode (spec and result), and the Markdown
// rendering of a completed report (statistics.hpp).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "pawprint/sim/episode.hpp"
#include "pawprint/sim/eval/sampling.hpp"

namespace pawprint::sim {

/// One episode's record in a report: the spec (index, expected outcome, mark, variation), the
/// config, and the result (outcome, reason, paw, errors, fall, clamps, times, state visits).
nlohmann::json episode_record(const EpisodeSpec& spec, const std::string& config,
                              const EpisodeResult& result);

/// The report (with by_config, statistics.hpp's complete_report) as Markdown.
std::string report_markdown(const nlohmann::json& report);

}  // namespace pawprint::sim
