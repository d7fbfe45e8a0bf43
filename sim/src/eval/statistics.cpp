// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/eval/statistics.hpp"

#include "pawprint/sim/eval/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

namespace pawprint::sim {

using nlohmann::json;

namespace {

json percentile(std::vector<double> v, double p) {
  if (v.empty()) return json();  // null: no data
  std::sort(v.begin(), v.end());
  const double k = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(k));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (k - static_cast<double>(i)) * (v[j] - v[i]);
}

/// j[key], or null when absent.
json field(const json& j, const char* key) { return j.contains(key) ? j[key] : json(); }

/// The midpoint of a record's two front paws ({{x, y}, {x, y}}, world).
std::pair<double, double> mid_paw(const json& paws) {
  return {0.5 * (paws[0][0].get<double>() + paws[1][0].get<double>()),
          0.5 * (paws[0][1].get<double>() + paws[1][1].get<double>())};
}

/// Breakdown keys of an episode: the floor, the lighting and the number of added distractors.
std::string floor_key(const json& e) {
  const json w = field(e, "world");
  return w.is_object() && w.contains("floor") && w["floor"].is_string()
             ? w["floor"].get<std::string>()
             : "config's";
}
std::string lighting_key(const json& e) {
  const json w = field(e, "world");
  return w.is_object() && w.contains("lighting") && w["lighting"].is_string()
             ? w["lighting"].get<std::string>()
             : "config's";
}
// The eval's red things (sampling.hpp kRedThingPrefix).
bool red_thing(const json& d) { return d.value("name", "").rfind(kRedThingPrefix, 0) == 0; }
std::string distractors_key(const json& e) {
  const json w = field(e, "world");
  int n = 0;
  if (w.is_object() && w.contains("distractors"))
    for (const json& d : w["distractors"]) n += !red_thing(d);
  return std::to_string(n);
}
std::string red_things_key(const json& e) {
  const json w = field(e, "world");
  int n = 0;
  if (w.is_object() && w.contains("distractors"))
    for (const json& d : w["distractors"]) n += red_thing(d);
  return std::to_string(n);
}

/// "none", "out_of_reach" or "reachable" (a reachable one beside the mark; records before
/// reachable second marks: "out_of_reach").
std::string second_marks_key(const json& e) {
  const json w = field(e, "world");
  if (!w.is_object() || !w.contains("second_marks") || w["second_marks"].empty()) return "none";
  for (const json& m : w["second_marks"])
    if (m.value("reachable", false)) return "reachable";
  return "out_of_reach";
}

/// The paw ended on something that is not the mark: its contact point, at the end, within the
/// footprint of a distractor where the eval placed it (half its size, plus 10 mm of paw and roll)
/// or of a second mark (half its diagonal, plus 10 mm), and not within the success distance of
/// the mark.
bool wrong_target_touch(const json& e, double success_mm) {
  const json end = field(e, "paw_end_m");
  const json d = field(e, "paw_to_mark_m");
  const json w = field(e, "world");
  if (!end.is_array() || !w.is_object()) return false;
  if (d.is_number() && d.get<double>() * 1e3 <= success_mm) return false;
  const double x = end[0].get<double>(), y = end[1].get<double>();
  const auto within = [&](const json& at, double radius_m) {
    return std::hypot(x - at[0].get<double>(), y - at[1].get<double>()) <= radius_m + 0.010;
  };
  if (w.contains("distractors"))
    for (const json& t : w["distractors"]) {
      // Records without a kind (older reports) are judged as round things.
      DistractorKind kind = DistractorKind::ball;
      for (const auto& [name, k] : distractor_kinds())
        if (name == t.value("kind", std::string())) kind = k;
      if (within(t["position_m"], distractor_radius_m(kind, t["size_m"].get<double>())))
        return true;
    }
  if (w.contains("second_marks"))
    for (const json& t : w["second_marks"])
      if (within(t["position_m"], t["size_m"].get<double>() * std::sqrt(0.5))) return true;
  return false;
}

/// The quarter of the zone a zone mark was drawn in ("unknown" for band regions and old records).
std::string quarter_key(const json& e) {
  const json q = field(e, "quarter");
  return q.is_string() ? q.get<std::string>() : "unknown";
}

json breakdown(const std::vector<json>& episodes, double success_mm,
               std::string (*key)(const json&)) {
  std::map<std::string, std::vector<json>> groups;
  for (const json& e : episodes) groups[key(e)].push_back(e);
  json out = json::object();
  for (const auto& [k, group] : groups) out[k] = summarise(group, success_mm);
  return out;
}

}  // namespace

std::string format_number(const char* format, double v) {
  if (std::isnan(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const std::vector<std::string>& zone_quarter_names() {
  static const std::vector<std::string> names{"front_outer", "front_inner", "back_outer",
                                              "back_inner"};
  return names;
}

std::string episode_kind(const json& e) {
  if (e.contains("kind") && e["kind"].is_string()) return e["kind"].get<std::string>();
  return e.value("expected", std::string("succeeded")) == "succeeded" ? "zone" : "far";
}

json summarise(const std::vector<json>& episodes, double success_mm) {
  int reachable = 0, successes = 0, near = 0, near_correct = 0, near_unreachable = 0,
      near_reached = 0, far = 0, far_correct = 0, falls = 0, claimed_missed = 0, wrong_target = 0,
      on_second_mark = 0;
  double near_reached_max_outside_m = 0.0;
  // Reachable marks the behaviour ended without reaching for (neither `succeeded` nor `missed`:
  // unreachable, lost, not_found, a time limit, ...), by outcome.
  int given_up = 0;
  json given_up_by_outcome = json::object();
  std::uint64_t clamped = 0;
  std::vector<double> errors_mm, locate_mm, wall_s, sim_s;
  for (const auto& e : episodes) {
    const bool fell = e["fell"].get<bool>();
    if (fell) ++falls;
    clamped += e.value("clamped_targets", std::uint64_t{0});
    wall_s.push_back(e["wall_time_s"].get<double>());
    sim_s.push_back(e["sim_time_s"].get<double>());
    const json d = field(e, "paw_to_mark_m");
    // A success the ground truth does not confirm (no measured paw counts as not confirmed).
    if (e["outcome"] == "succeeded" && !(d.is_number() && d.get<double>() * 1e3 <= success_mm))
      ++claimed_missed;
    wrong_target += wrong_target_touch(e, success_mm);
    // The paw on a second mark (reachable, beside the mark: either may be touched).
    const json touched = field(e, "touched_mark");
    if (touched.is_string() && touched.get<std::string>().rfind(kSecondMarkPrefix, 0) == 0 &&
        d.is_number() && d.get<double>() * 1e3 <= success_mm)
      ++on_second_mark;
    const json located = field(e, "locate_error_m");
    if (located.is_number()) locate_mm.push_back(located.get<double>() * 1e3);
    const std::string kind = episode_kind(e);
    if (kind == "zone") {
      ++reachable;
      if (e["outcome"] == "succeeded" && d.is_number() && d.get<double>() * 1e3 <= success_mm &&
          !fell)
        ++successes;
      if (d.is_number()) errors_mm.push_back(d.get<double>() * 1e3);
      const std::string outcome = e["outcome"].get<std::string>();
      if (outcome != "succeeded" && outcome != "missed") {
        ++given_up;
        given_up_by_outcome[outcome] = given_up_by_outcome.value(outcome, 0) + 1;
      }
    } else if (kind == "near_miss") {
      // Right: `unreachable`, or the paw truly on the mark (the zone is computed on a grid and
      // the mark located within millimetres: at its edge either is right; a miss, a claimed
      // success that missed, lost or a time-out is wrong).
      ++near;
      if (e["outcome"] == "unreachable") {
        ++near_unreachable;
      } else if (e["outcome"] == "succeeded" && d.is_number() &&
                 d.get<double>() * 1e3 <= success_mm && !fell) {
        ++near_reached;
        const json outside = field(e, "zone_distance_m");
        if (outside.is_number())
          near_reached_max_outside_m = std::max(near_reached_max_outside_m, outside.get<double>());
      }
      near_correct = near_unreachable + near_reached;
    } else {
      ++far;
      if (e["outcome"] == "unreachable") ++far_correct;
    }
  }
  const auto rate = [](int k, int n) { return n ? json(static_cast<double>(k) / n) : json(); };
  json s;
  s["episodes"] = episodes.size();
  s["reachable_episodes"] = reachable;
  s["successes"] = successes;
  s["success_rate"] = rate(successes, reachable);
  s["success_mm"] = success_mm;
  s["error_mm"] = {{"median", percentile(errors_mm, 0.5)},
                   {"p95", percentile(errors_mm, 0.95)},
                   {"max", percentile(errors_mm, 1.0)}};
  s["claimed_success_missed"] = claimed_missed;
  s["wrong_target_touches"] = wrong_target;
  s["second_mark_touches"] = on_second_mark;
  s["reachable_given_up"] = given_up;
  s["reachable_given_up_by_outcome"] = given_up_by_outcome;
  s["locate_error_mm"] = {{"episodes", locate_mm.size()},
                          {"median", percentile(locate_mm, 0.5)},
                          {"p95", percentile(locate_mm, 0.95)},
                          {"max", percentile(locate_mm, 1.0)}};
  s["near_miss_episodes"] = near;
  s["near_miss_correct"] = near_correct;
  s["near_miss_correct_rate"] = rate(near_correct, near);
  s["near_miss_unreachable"] = near_unreachable;
  s["near_miss_reached"] = near_reached;
  s["near_miss_reached_max_outside_m"] = near_reached ? json(near_reached_max_outside_m) : json();
  s["far_episodes"] = far;
  s["far_correct"] = far_correct;
  s["far_correct_rate"] = rate(far_correct, far);
  // Both kinds that should end `unreachable` (the breakdown tables).
  s["unreachable_episodes"] = near + far;
  s["unreachable_correct"] = near_correct + far_correct;
  s["unreachable_correct_rate"] = rate(near_correct + far_correct, near + far);
  s["falls"] = falls;
  s["clamped_targets"] = clamped;
  s["sim_time_s"] = {{"median", percentile(sim_s, 0.5)}, {"max", percentile(sim_s, 1.0)}};
  s["wall_time_s"] = {{"median", percentile(wall_s, 0.5)}, {"max", percentile(wall_s, 1.0)}};
  return s;
}

json check_targets(const json& s, const Targets& t, const json& by_quarter) {
  const bool has_reachable = s["reachable_episodes"].get<int>() > 0;
  // pass: null (n/a) when there is nothing to judge.
  auto at_least = [](const json& v, double bound, bool judged) -> json {
    if (!judged) return json();
    return v.is_number() && v.get<double>() >= bound - 1e-12;
  };
  auto at_most = [](const json& v, double bound, bool judged) -> json {
    if (!judged) return json();
    return v.is_number() && v.get<double>() <= bound + 1e-12;
  };
  auto line = [](const std::string& name, const json& value, const std::string& bound,
                 const char* unit, const json& pass) {
    return json{{"name", name}, {"value", value}, {"bound", bound}, {"unit", unit}, {"pass", pass}};
  };
  const std::string percent_bound = ">= " + format_number("%.0f %%", 100 * t.min_success_rate);
  json out = json::array();
  out.push_back(line("success inside the zone", s["success_rate"], percent_bound, "%",
                     at_least(s["success_rate"], t.min_success_rate, has_reachable)));
  out.push_back(line("error median (mm)", s["error_mm"]["median"],
                     "<= " + format_number("%.1f mm", t.max_median_mm), "mm",
                     at_most(s["error_mm"]["median"], t.max_median_mm, has_reachable)));
  out.push_back(line("error p95 (mm)", s["error_mm"]["p95"],
                     "<= " + format_number("%.1f mm", t.max_p95_mm), "mm",
                     at_most(s["error_mm"]["p95"], t.max_p95_mm, has_reachable)));
  out.push_back(line("claimed successes that missed", s["claimed_success_missed"],
                     "<= " + std::to_string(t.max_claimed_success_missed), "count",
                     s["claimed_success_missed"].get<int>() <= t.max_claimed_success_missed));
  out.push_back(
      line("right outcome just outside the zone (near miss: `unreachable` or truly reached)",
           s["near_miss_correct_rate"],
           ">= " + format_number("%.0f %%", 100 * t.min_near_miss_correct_rate), "%",
           at_least(s["near_miss_correct_rate"], t.min_near_miss_correct_rate,
                    s["near_miss_episodes"].get<int>() > 0)));
  out.push_back(line(
      "correct `unreachable` far out of reach", s["far_correct_rate"],
      ">= " + format_number("%.0f %%", 100 * t.min_far_correct_rate), "%",
      at_least(s["far_correct_rate"], t.min_far_correct_rate, s["far_episodes"].get<int>() > 0)));
  out.push_back(line("wrong-target touches (the paw on a distractor)", s["wrong_target_touches"],
                     "<= 0", "count", s["wrong_target_touches"].get<int>() <= 0));
  out.push_back(line("falls", s["falls"], "<= " + std::to_string(t.max_falls), "count",
                     s["falls"].get<int>() <= t.max_falls));
  out.push_back(line("joint targets clamped by the backend", s["clamped_targets"],
                     "<= " + std::to_string(t.max_clamped_targets), "count",
                     s["clamped_targets"].get<std::uint64_t>() <= t.max_clamped_targets));
  out.push_back(line(
      "simulated time per episode, median (s)", s["sim_time_s"]["median"],
      "<= " + format_number("%.0f s", t.max_sim_time_median_s), "s",
      at_most(s["sim_time_s"]["median"], t.max_sim_time_median_s, s["episodes"].get<int>() > 0)));
  const double lo = t.quarter_success_rate - t.quarter_tolerance;
  const double hi = t.quarter_success_rate + t.quarter_tolerance;
  for (const std::string& q : zone_quarter_names()) {
    const json qs = by_quarter.contains(q) ? by_quarter[q] : json();
    const bool judged = qs.is_object() && qs["reachable_episodes"].get<int>() > 0;
    const json value = judged ? qs["success_rate"] : json();
    json pass;
    if (judged) pass = value.get<double>() >= lo - 1e-12 && value.get<double>() <= hi + 1e-12;
    out.push_back(line("success in quarter " + q, value,
                       format_number("%.0f", 100 * t.quarter_success_rate) + " ± " +
                           format_number("%.0f", 100 * t.quarter_tolerance) + " %",
                       "%", pass));
  }
  return out;
}

void complete_report(json& report, const Targets& targets) {
  const double success_mm = report["success_mm"].get<double>();
  json by_config = json::object();
  bool all_pass = true;
  for (const auto& config : report["configs"]) {
    std::vector<json> mine;
    for (const auto& e : report["episodes"])
      if (e["config"] == config) mine.push_back(e);
    json c;
    c["summary"] = summarise(mine, success_mm);
    std::vector<json> in_zone;
    for (const json& e : mine)
      if (episode_kind(e) == "zone") in_zone.push_back(e);
    c["by_quarter"] = breakdown(in_zone, success_mm, quarter_key);
    c["targets"] = check_targets(c["summary"], targets, c["by_quarter"]);
    for (const auto& t : c["targets"])
      if (t["pass"].is_boolean() && !t["pass"].get<bool>()) all_pass = false;
    // The zone's world offset against the ground truth: the front paws' contacts when the mark
    // was located minus the zone's (median over the episodes), beside the offset the marks used.
    if (report.contains("zones") && report["zones"].contains(config.get<std::string>())) {
      const json& z = report["zones"][config.get<std::string>()];
      // Marks laid by the standing robot (mark_drawn_m): how far its front paws moved from where
      // they stood when it was laid to where they stood when it was located.
      std::vector<double> moved;
      for (const json& e : mine) {
        const json f = field(e, "front_paws_at_locate_m");
        const json s = field(e, "front_paws_in_stance_m");
        if (!f.is_array() || !s.is_array() || !e.contains("mark_drawn_m")) continue;
        const auto [fx, fy] = mid_paw(f);
        const auto [sx, sy] = mid_paw(s);
        moved.push_back(std::hypot(fx - sx, fy - sy));
      }
      // Else (marks placed from the planned stance) the offset the marks used against the one
      // measured at locate.
      std::vector<double> dx, dy;
      if (moved.empty() && z.contains("front_contacts_mean_m")) {
        for (const json& e : mine) {
          const json f = field(e, "front_paws_at_locate_m");
          if (!f.is_array()) continue;
          const auto [fx, fy] = mid_paw(f);
          dx.push_back(fx - z["front_contacts_mean_m"][0].get<double>());
          dy.push_back(fy - z["front_contacts_mean_m"][1].get<double>());
        }
      }
      if (!moved.empty()) {
        c["laid_mark_check"] = {
            {"episodes", moved.size()},
            {"paws_moved_median_mm", percentile(moved, 0.5).get<double>() * 1e3},
            {"paws_moved_p95_mm", percentile(moved, 0.95).get<double>() * 1e3},
            {"paws_moved_max_mm", *std::max_element(moved.begin(), moved.end()) * 1e3}};
      } else if (!dx.empty()) {
        const double mx = percentile(dx, 0.5).get<double>(), my = percentile(dy, 0.5).get<double>();
        const double ux = z["world_offset_m"][0].get<double>(),
                     uy = z["world_offset_m"][1].get<double>();
        c["zone_offset_check"] = {{"used_m", {ux, uy}},
                                  {"measured_median_m", {mx, my}},
                                  {"episodes", dx.size()},
                                  {"difference_mm", std::hypot(mx - ux, my - uy) * 1e3}};
      }
    }
    c["by_floor"] = breakdown(mine, success_mm, floor_key);
    c["by_lighting"] = breakdown(mine, success_mm, lighting_key);
    c["by_distractors"] = breakdown(mine, success_mm, distractors_key);
    c["by_red_things"] = breakdown(mine, success_mm, red_things_key);
    c["by_second_marks"] = breakdown(mine, success_mm, second_marks_key);
    by_config[config.get<std::string>()] = c;
  }
  report["by_config"] = by_config;
  report["targets_passed"] = all_pass;
  report["min_episodes_for_targets"] = targets.min_episodes;
}

json merge_reports(const std::vector<json>& reports, const std::vector<std::string>& labels) {
  if (reports.empty()) throw std::invalid_argument("eval merge: no reports");
  const json& first = reports.front();
  const char* same[] = {
      "configs",          "seed",   "episodes_requested", "success_mm", "unreachable_share",
      "world_variations", "region", "max_time_s"};
  json merged = first;
  merged["episodes"] = json::array();
  merged["shard"] = "merged";
  merged["shards"] = json::array();
  std::set<std::pair<int, std::string>> seen;
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const json& rep = reports[r];
    const std::string& label = labels.at(r);
    if (!rep.is_object() || !rep.contains("episodes") || !rep.contains("configs"))
      throw std::invalid_argument(label + ": not a pawprint eval report (no episodes/configs)");
    for (const char* key : same) {
      // The region's numbers must agree; its file path may differ between machines.
      auto comparable = [&](const json& j) {
        json v = field(j, key);
        if (v.is_object()) v.erase("file");
        return v;
      };
      if (comparable(rep) != comparable(first))
        throw std::invalid_argument(label + ": '" + key + "' differs from " + labels.front() +
                                    " (" + field(rep, key).dump() + " vs " +
                                    field(first, key).dump() + "): not slices of one run");
    }
    merged["shards"].push_back(field(rep, "shard"));
    for (const json& e : rep["episodes"]) {
      const auto id = std::make_pair(e["index"].get<int>(), e["config"].get<std::string>());
      if (!seen.insert(id).second)
        throw std::invalid_argument(label + ": episode " + std::to_string(id.first) + " of " +
                                    id.second + " is in two reports (overlapping shards)");
      merged["episodes"].push_back(e);
    }
  }
  std::vector<json> episodes(merged["episodes"].begin(), merged["episodes"].end());
  const json configs = first["configs"];
  auto config_rank = [&](const json& e) {
    return std::find(configs.begin(), configs.end(), e["config"]) - configs.begin();
  };
  std::stable_sort(episodes.begin(), episodes.end(), [&](const json& a, const json& b) {
    if (a["index"] != b["index"]) return a["index"].get<int>() < b["index"].get<int>();
    return config_rank(a) < config_rank(b);
  });
  merged["episodes"] = episodes;
  complete_report(merged);
  return merged;
}

}  // namespace pawprint::sim
