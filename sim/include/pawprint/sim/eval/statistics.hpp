// SPDX-License-Identifier: Apache-2.0
// `pawprint eval`'s statistics over episode records (report.hpp): summaries by configuration and
// by world variation, the issue-7 targets, and the merge of shard reports into one run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pawprint::sim {

/// The issue-7 targets per configuration.
struct Targets {
  double min_success_rate = 0.98;  ///< on reachable marks
  double max_median_mm = 4.0;
  double max_p95_mm = 8.0;
  int max_falls = 0;
  double min_unreachable_correct_rate = 1.0;
  std::uint64_t max_clamped_targets = 0;  ///< the backend's clamp report
  int min_episodes = 200;                 ///< below: the run is too small to claim the targets
};

/// Summary of a set of episode records (the JSON objects of a report's "episodes").
nlohmann::json summarise(const std::vector<nlohmann::json>& episodes, double success_mm);
/// Checks a summary against the targets: [{name, value, bound, pass|null (n/a)}].
nlohmann::json check_targets(const nlohmann::json& summary, const Targets& targets);

/// Recomputes a report's "by_config" (summary, targets, breakdown by floor / lighting /
/// distractors) and "targets_passed" from its "episodes".
void complete_report(nlohmann::json& report, const Targets& targets = {});
/// Joins shard reports of one run (same configs, seed, episodes, variations, region); throws
/// std::invalid_argument naming the mismatch or a duplicate episode.
nlohmann::json merge_reports(const std::vector<nlohmann::json>& reports,
                             const std::vector<std::string>& labels);

/// `v` printed with a printf `format`, or "–" for NaN (no data): the reports' numbers.
std::string format_number(const char* format, double v);

}  // namespace pawprint::sim
