// SPDX-License-Identifier: Apache-2.0
// `pawprint eval`'s statistics over episode records (report.hpp): summaries by configuration and
// by world variation and by quarter of the reach zone, the issue-14 targets, and the merge of
// shard reports into one run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pawprint::sim {

/// The issue-14 targets per configuration (docs/evaluation.md).
struct Targets {
  double min_success_rate = 0.99;  ///< on marks inside the zone (kind zone)
  double max_median_mm = 3.0;      ///< paw-to-mark error on those marks
  double max_p95_mm = 6.0;
  /// Outcome `succeeded` but the paw (ground truth) farther than --success-mm: any kind.
  int max_claimed_success_missed = 0;
  double min_near_miss_correct_rate = 1.0;  ///< `unreachable` just outside the zone
  double min_far_correct_rate = 1.0;        ///< `unreachable` far out of reach
  int max_falls = 0;
  std::uint64_t max_clamped_targets = 0;  ///< the backend's clamp report
  double max_sim_time_median_s = 25.0;    ///< simulated time per episode, median
  /// Every quarter of the zone: success rate within quarter_tolerance of quarter_success_rate.
  double quarter_success_rate = 0.99;
  double quarter_tolerance = 0.02;
  int min_episodes = 200;  ///< below: the run is too small to claim the targets
};

/// The quarters of a paw's usable zone (sampling.hpp: zone_quarter), in report order.
const std::vector<std::string>& zone_quarter_names();

/// An episode record's mark kind: "zone", "near_miss" or "far" (records without "kind", from
/// older reports: "zone" if expected succeeded, else "far").
std::string episode_kind(const nlohmann::json& episode);

/// Summary of a set of episode records (the JSON objects of a report's "episodes").
nlohmann::json summarise(const std::vector<nlohmann::json>& episodes, double success_mm);
/// Checks a summary against the targets: [{name, value, bound, unit, pass|null (n/a)}];
/// `by_quarter` (quarter name → summary of the zone episodes there) adds one line per quarter.
nlohmann::json check_targets(const nlohmann::json& summary, const Targets& targets,
                             const nlohmann::json& by_quarter = nlohmann::json::object());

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
