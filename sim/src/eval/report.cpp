// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/eval/report.hpp"

#include <cmath>
#include <sstream>

#include "pawprint/sim/eval/statistics.hpp"

namespace pawprint::sim {

using nlohmann::json;

json episode_record(const EpisodeSpec& drawn_spec, const std::string& config,
                    const EpisodeResult& r, const SamplingZone* zone) {
  json j;
  // The mark where it was laid by the standing robot (EpisodeOptions::lay_mark_in_stance).
  EpisodeSpec drawn = drawn_spec;
  if (r.mark_laid) {
    drawn.mark_m = r.mark_laid->first;
    drawn.mark_yaw_rad = r.mark_laid->second;
    j["mark_drawn_m"] = {drawn_spec.mark_m.x(), drawn_spec.mark_m.y()};
  }
  // Second marks where they were laid (their drawn places: `drawn_m`).
  for (std::size_t k = 0; k < drawn.second_marks.size(); ++k)
    for (const LaidMark& m : r.other_marks_laid)
      if (m.name == kSecondMarkPrefix + std::to_string(k)) {
        drawn.second_marks[k].position_m = m.position_m;
        drawn.second_marks[k].yaw_rad = m.yaw_rad;
      }
  std::optional<StanceJudgement> judged;
  // Judged where the paws stood when the mark was located (what the decision was made from),
  // else when the first state was left.
  const auto& paws = r.front_paws_at_locate_m ? r.front_paws_at_locate_m : r.front_paws_in_stance_m;
  if (zone != nullptr && paws) judged = judge_in_stance(drawn, *zone, *paws);
  const EpisodeSpec& spec = judged ? judged->spec : drawn;
  j["index"] = spec.index;
  j["config"] = config;
  j["expected"] = spec.reachable ? "succeeded" : "unreachable";
  j["kind"] = mark_kind_name(spec.kind);
  j["quarter"] = spec.quarter.empty() ? json() : json(spec.quarter);
  if (judged) {
    j["drawn_as"] = mark_kind_name(judged->drawn_as);
    j["stance_offset_m"] = {judged->offset_m.x(), judged->offset_m.y()};
    j["stance_yaw_rad"] = judged->yaw_rad;
    j["judged_floor_m"] = {judged->floor_m.x(), judged->floor_m.y()};
    j["zone_distance_m"] = judged->zone_distance_m;
  }
  j["mark_m"] = {spec.mark_m.x(), spec.mark_m.y()};
  j["mark_yaw_rad"] = spec.mark_yaw_rad;
  j["world"] = variation_json(spec);
  for (std::size_t k = 0; k < drawn_spec.second_marks.size() && !r.other_marks_laid.empty(); ++k)
    j["world"]["second_marks"][k]["drawn_m"] = {drawn_spec.second_marks[k].position_m.x(),
                                                drawn_spec.second_marks[k].position_m.y()};
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["paw"] = r.leg ? json(std::string(leg_name(*r.leg))) : json();
  j["paw_to_mark_m"] = r.paw_to_mark_m ? json(*r.paw_to_mark_m) : json();
  j["touched_mark"] = r.touched_mark.empty() ? json() : json(r.touched_mark);
  j["paw_end_m"] = r.paw_end_m ? json{r.paw_end_m->x(), r.paw_end_m->y()} : json();
  j["locate_error_m"] = r.locate_error_m ? json(*r.locate_error_m) : json();
  j["front_paws_at_locate_m"] =
      r.front_paws_at_locate_m
          ? json{{(*r.front_paws_at_locate_m)[0].x(), (*r.front_paws_at_locate_m)[0].y()},
                 {(*r.front_paws_at_locate_m)[1].x(), (*r.front_paws_at_locate_m)[1].y()}}
          : json();
  j["front_paws_in_stance_m"] =
      r.front_paws_in_stance_m
          ? json{{(*r.front_paws_in_stance_m)[0].x(), (*r.front_paws_in_stance_m)[0].y()},
                 {(*r.front_paws_in_stance_m)[1].x(), (*r.front_paws_in_stance_m)[1].y()}}
          : json();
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

/// "k/n (r %)" or "–" when n is 0.
std::string counted(const json& s, const char* k, const char* n) {
  const int total = s[n].get<int>();
  if (total == 0) return "–";
  return std::to_string(s[k].get<int>()) + "/" + std::to_string(total) + " (" +
         format_number("%.1f %%", 100.0 * s[k].get<int>() / total) + ")";
}

/// "3 (unreachable 2, lost 1)", or "0".
std::string given_up_text(const json& s) {
  std::string out = std::to_string(s.value("reachable_given_up", 0));
  if (!s.contains("reachable_given_up_by_outcome")) return out;
  std::string parts;
  for (const auto& [outcome, n] : s["reachable_given_up_by_outcome"].items())
    parts += (parts.empty() ? "" : ", ") + outcome + " " + std::to_string(n.get<int>());
  return parts.empty() ? out : out + " (" + parts + ")";
}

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
       << " inside the zone, " << s["near_miss_episodes"].get<int>() << " just outside, "
       << s["far_episodes"].get<int>() << " far) |\n"
       << "| success inside the zone | "
       << format_number("%.1f %%", 100 * number_or_nan(s["success_rate"])) << " |\n"
       << "| error median / p95 / max | "
       << format_number("%.1f", number_or_nan(s["error_mm"]["median"])) << " / "
       << format_number("%.1f", number_or_nan(s["error_mm"]["p95"])) << " / "
       << format_number("%.1f", number_or_nan(s["error_mm"]["max"])) << " mm |\n"
       << "| claimed successes that missed (outcome `succeeded`, paw > "
       << format_number("%.0f", report["success_mm"].get<double>()) << " mm) | "
       << s["claimed_success_missed"].get<int>() << " |\n"
       << "| locate error median / p95 / max (located target to the mark, "
       << s["locate_error_mm"]["episodes"].get<int>() << " episodes) | "
       << format_number("%.1f", number_or_nan(s["locate_error_mm"]["median"])) << " / "
       << format_number("%.1f", number_or_nan(s["locate_error_mm"]["p95"])) << " / "
       << format_number("%.1f", number_or_nan(s["locate_error_mm"]["max"])) << " mm |\n"
       << "| right outcome just outside the zone (near miss: `unreachable`, or the paw truly on "
          "it) | "
       << counted(s, "near_miss_correct", "near_miss_episodes") << " |\n"
       << "| near misses `unreachable` / truly reached (farthest outside the zone) | "
       << s.value("near_miss_unreachable", 0) << " / " << s.value("near_miss_reached", 0)
       << (s.value("near_miss_reached", 0) > 0
               ? " (" +
                     format_number("%.1f mm",
                                   1e3 * number_or_nan(s["near_miss_reached_max_outside_m"])) +
                     ")"
               : std::string())
       << " |\n"
       << "| correct `unreachable` far out of reach | " << counted(s, "far_correct", "far_episodes")
       << " |\n"
       << "| wrong-target touches (the paw on a distractor) | "
       << s.value("wrong_target_touches", 0) << " |\n"
       << "| the paw on a reachable second mark instead (either may be touched) | "
       << s.value("second_mark_touches", 0) << " |\n"
       << "| reachable marks given up on (ended neither `succeeded` nor `missed`) | "
       << given_up_text(s) << " |\n"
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
        const std::string unit = t.value("unit", std::string("count"));
        value = unit == "mm"  ? format_number("%.1f mm", v)
                : unit == "%" ? format_number("%.1f %%", 100 * v)
                : unit == "s" ? format_number("%.1f s", v)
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
    if (report.contains("zones") && report["zones"].contains(config)) {
      const json& z = report["zones"][config];
      md << "\nZone of posture `" << z.value("posture", std::string("?")) << "`";
      if (z.contains("picture"))
        md << " (marks by outcome: `" << z["picture"].get<std::string>()
           << "`: green success, red miss or claimed success that "
              "missed, blue correct `unreachable`, orange wrong "
              "`unreachable`)";
      md << ". Quarters per paw: front / back at the median x of its usable cells, outer / "
            "inner at their median |y| (floor coordinates of the stance):\n\n"
         << "| paw | usable (cm²) | median x (m) | median \\|y\\| (m) |\n|---|---|---|---|\n";
      for (const json& p : z["paws"])
        md << "| " << p["leg"].get<std::string>() << " | "
           << format_number("%.1f", number_or_nan(p["usable_cm2"])) << " | "
           << format_number("%.3f", number_or_nan(p["median_x_m"])) << " | "
           << format_number("%.3f", number_or_nan(p["median_abs_y_m"])) << " |\n";
    }
    if (c.contains("zone_offset_check")) {
      const json& k = c["zone_offset_check"];
      md << "\nZone → world offset: used (" << format_number("%.4f", k["used_m"][0].get<double>())
         << ", " << format_number("%.4f", k["used_m"][1].get<double>())
         << ") m (front paws planted from the start); measured when the mark was located (front "
            "paws' ground-truth contacts − the zone's, median of "
         << k["episodes"].get<int>() << ") ("
         << format_number("%.4f", k["measured_median_m"][0].get<double>()) << ", "
         << format_number("%.4f", k["measured_median_m"][1].get<double>())
         << ") m: " << format_number("%.1f", k["difference_mm"].get<double>())
         << " mm apart (the marks are that far from where the zone puts them).\n";
    }
    if (c.contains("laid_mark_check")) {
      const json& k = c["laid_mark_check"];
      md << "\nMarks laid by the robot as it stood when its first state ended; its front paws' "
            "midpoint then moved by "
         << format_number("%.1f", k["paws_moved_median_mm"].get<double>()) << " mm median, "
         << format_number("%.1f", k["paws_moved_p95_mm"].get<double>()) << " p95, "
         << format_number("%.1f", k["paws_moved_max_mm"].get<double>())
         << " max, until the mark was located (" << k["episodes"].get<int>()
         << " episodes; each mark is judged where they stood then).\n";
    }
    if (c.contains("by_quarter") && !c["by_quarter"].empty())
      md << breakdown_table("quarter of the zone", c["by_quarter"]);
    md << breakdown_table("floor", c["by_floor"]) << breakdown_table("lighting", c["by_lighting"])
       << breakdown_table("distractors", c["by_distractors"])
       << breakdown_table("red things (not the mark)", c["by_red_things"]);
    if (c.contains("by_second_marks")) md << breakdown_table("second marks", c["by_second_marks"]);
  }
  return md.str();
}

std::array<std::uint8_t, 3> outcome_colour(const json& e, double success_mm) {
  const std::string kind = episode_kind(e);
  const std::string outcome = e.value("outcome", std::string());
  const json d = e.contains("paw_to_mark_m") ? e["paw_to_mark_m"] : json();
  const bool fell = e.value("fell", false);
  // green: a true success (inside the zone, or a near miss the paw truly reached)
  if (kind != "far" && outcome == "succeeded" && d.is_number() &&
      d.get<double>() * 1e3 <= success_mm && !fell)
    return {0, 200, 0};
  if (outcome == "unreachable") {
    if (kind == "zone") return {255, 150, 0};  // orange: wrong unreachable
    return {40, 90, 255};                      // blue: correct unreachable
  }
  return {230, 0, 0};  // red: a miss, a claimed success that missed, any other outcome
}

std::vector<skills::ZoneMarker> outcome_markers(const json& report, const std::string& config,
                                                const Eigen::Vector2d& world_offset_m) {
  const double success_mm = report["success_mm"].get<double>();
  std::vector<skills::ZoneMarker> out;
  for (const json& e : report["episodes"]) {
    if (e["config"] != config) continue;
    skills::ZoneMarker m;
    // Where it was judged (judged_floor_m: in the stance the paws stood in) if known.
    const json& judged = e.contains("judged_floor_m") ? e["judged_floor_m"] : json();
    const Eigen::Vector2d mark(e["mark_m"][0].get<double>(), e["mark_m"][1].get<double>());
    m.floor_m = judged.is_array()
                    ? Eigen::Vector2d(judged[0].get<double>(), judged[1].get<double>())
                    : Eigen::Vector2d(mark - world_offset_m);
    m.rgb = outcome_colour(e, success_mm);
    out.push_back(m);
  }
  return out;
}

}  // namespace pawprint::sim
