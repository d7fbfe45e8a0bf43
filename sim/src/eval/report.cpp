// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/eval/report.hpp"

#include <cmath>
#include <sstream>

#include "pawprint/sim/eval/statistics.hpp"

namespace pawprint::sim {

using nlohmann::json;

json episode_record(const EpisodeSpec& spec, const std::string& config, const EpisodeResult& r) {
  json j;
  j["index"] = spec.index;
  j["config"] = config;
  j["expected"] = spec.reachable ? "succeeded" : "unreachable";
  j["mark_m"] = {spec.mark_m.x(), spec.mark_m.y()};
  j["mark_yaw_rad"] = spec.mark_yaw_rad;
  j["world"] = variation_json(spec);
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["paw"] = r.leg ? json(std::string(leg_name(*r.leg))) : json();
  j["paw_to_mark_m"] = r.paw_to_mark_m ? json(*r.paw_to_mark_m) : json();
  j["locate_error_m"] = r.locate_error_m ? json(*r.locate_error_m) : json();
  j["fell"] = r.fell;
  j["clamped_targets"] = r.clamped_targets;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  // The state machine's visits (name, entered, left; left < 0: still current), to see where a
  // failing episode went wrong.
  j["states"] = json::array();
  for (const StateVisit& v : r.states)
    j["states"].push_back({{"name", v.name},
                           {"entered_s", v.entered_s},
                           {"left_s", v.left_s},
                           {"outcome", v.outcome}});
  return j;
}

namespace {

double number_or_nan(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

std::string summary_row(const std::string& label, const json& s) {
  std::ostringstream row;
  row << "| " << label << " | " << s["episodes"].get<int>() << " | "
      << (s["success_rate"].is_number() ? std::to_string(s["successes"].get<int>()) + "/" +
                                              std::to_string(s["reachable_episodes"].get<int>())
                                        : std::string("–"))
      << " | " << format_number("%.1f", number_or_nan(s["error_mm"]["median"])) << " / "
      << format_number("%.1f", number_or_nan(s["error_mm"]["p95"])) << " / "
      << format_number("%.1f", number_or_nan(s["error_mm"]["max"])) << " | "
      << (s["unreachable_correct_rate"].is_number()
              ? std::to_string(s["unreachable_correct"].get<int>()) + "/" +
                    std::to_string(s["unreachable_episodes"].get<int>())
              : std::string("–"))
      << " | " << s["falls"].get<int>() << " |\n";
  return row.str();
}

std::string breakdown_table(const std::string& title, const json& groups) {
  std::string out = "\n| " + title +
                    " | episodes | success | error median / p95 / max (mm) | correct "
                    "`unreachable` | falls |\n|---|---|---|---|---|---|\n";
  for (const auto& group : groups.items()) out += summary_row(group.key(), group.value());
  return out;
}

}  // namespace

std::string report_markdown(const json& report) {
  std::ostringstream md;
  md << "# pawprint eval\n\n"
     << "Seed " << report["seed"] << ", " << report["episodes_requested"]
     << " episodes per configuration (shard " << report["shard"].get<std::string>()
     << "), world variations: " << report["world_variations"].get<std::string>()
     << ", region: " << report["region"]["file"].get<std::string>() << ", success: paw within "
     << format_number("%.0f", report["success_mm"].get<double>())
     << " mm of the mark centre and no fall.\n\n"
     << "**Targets: " << (report["targets_passed"].get<bool>() ? "PASS" : "FAIL") << "**";
  const int min_n = report.value("min_episodes_for_targets", 200);
  md << "\n";
  for (const auto& item : report["by_config"].items()) {
    const std::string& config = item.key();
    const json& c = item.value();
    const json& s = c["summary"];
    md << "\n## `" << config << "`\n\n"
       << "| metric | value |\n|---|---|\n"
       << "| episodes | " << s["episodes"].get<int>() << " (" << s["reachable_episodes"].get<int>()
       << " reachable, " << s["unreachable_episodes"].get<int>() << " out of reach) |\n"
       << "| success on reachable marks | "
       << format_number("%.1f %%", 100 * number_or_nan(s["success_rate"])) << " |\n"
       << "| error median / p95 / max | "
       << format_number("%.1f", number_or_nan(s["error_mm"]["median"])) << " / "
       << format_number("%.1f", number_or_nan(s["error_mm"]["p95"])) << " / "
       << format_number("%.1f", number_or_nan(s["error_mm"]["max"])) << " mm |\n"
       << "| correct `unreachable` | "
       << format_number("%.1f %%", 100 * number_or_nan(s["unreachable_correct_rate"])) << " |\n"
       << "| falls | " << s["falls"].get<int>() << " |\n"
       << "| joint targets clamped by the backend | " << s["clamped_targets"] << " |\n"
       << "| simulated time per episode, median / max | "
       << format_number("%.1f", number_or_nan(s["sim_time_s"]["median"])) << " / "
       << format_number("%.1f", number_or_nan(s["sim_time_s"]["max"])) << " s |\n"
       << "| wall time per episode, median / max | "
       << format_number("%.1f", number_or_nan(s["wall_time_s"]["median"])) << " / "
       << format_number("%.1f", number_or_nan(s["wall_time_s"]["max"])) << " s |\n";
    md << "\n| target | value | bound | result |\n|---|---|---|---|\n";
    for (const auto& t : c["targets"]) {
      std::string value = "–";
      if (t["value"].is_number()) {
        const double v = t["value"].get<double>();
        const std::string name = t["name"].get<std::string>();
        value =
            name.find("mm") != std::string::npos ? format_number("%.1f mm", v)
            : name.find("success") != std::string::npos || name.find("unreach") != std::string::npos
                ? format_number("%.1f %%", 100 * v)
                : format_number("%.0f", v);
      }
      md << "| " << t["name"].get<std::string>() << " | " << value << " | "
         << t["bound"].get<std::string>() << " | "
         << (t["pass"].is_boolean() ? (t["pass"].get<bool>() ? "pass" : "**FAIL**") : "n/a")
         << " |\n";
    }
    if (s["episodes"].get<int>() < min_n)
      md << "\nOnly " << s["episodes"].get<int>() << " episodes: the issue's targets are claimed "
         << "over at least " << min_n << ".\n";
    md << breakdown_table("floor", c["by_floor"]) << breakdown_table("lighting", c["by_lighting"])
       << breakdown_table("distractors", c["by_distractors"]);
  }
  return md.str();
}

}  // namespace pawprint::sim
