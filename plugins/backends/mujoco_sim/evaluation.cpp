// SPDX-License-Identifier: Apache-2.0
#include "evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mujoco_sim.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/config_node.hpp"
#include "pawprint/runtime/pipeline.hpp"

namespace pawprint::sim {

using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
/// A paw ball's footprint radius (ball radius plus a little slip), kept clear of distractors.
constexpr double kFootRadiusM = 0.015;

// --- Region file ---------------------------------------------------------------------------

void read_interval(const ConfigNode& n, double lo_limit, double hi_limit, double scale,
                   Interval& out) {
  if (!n.present()) return;
  const auto v = n.as_numbers(2);
  if (!v) return;
  const double lo = (*v)[0], hi = (*v)[1];
  if (!(lo >= lo_limit && hi <= hi_limit && lo <= hi)) {
    std::ostringstream msg;
    msg << "must be [lo, hi] with " << lo_limit << " <= lo <= hi <= " << hi_limit;
    n.error(msg.str());
    return;
  }
  out = {lo * scale, hi * scale};
}

void read_band(const ConfigNode& n, Interval& x, Interval& abs_y,
               const std::vector<std::string>& extra_keys = {}) {
  if (!n.expect_map()) return;
  std::vector<std::string> keys{"x_m", "abs_y_m"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  n.check_keys(keys);
  if (n.require("x_m")) read_interval(n["x_m"], -2.0, 2.0, 1.0, x);
  if (n.require("abs_y_m")) read_interval(n["abs_y_m"], 0.0, 2.0, 1.0, abs_y);
}

std::optional<SamplingRegion> read_region(const ConfigNode& root) {
  Diagnostics& diagnostics = root.diagnostics();
  const std::size_t errors_before = diagnostics.error_count();
  SamplingRegion r;
  r.source = root.file();
  if (!root.expect_map()) return std::nullopt;
  root.check_keys({"schema_version", "reachable", "out_of_reach", "mark_yaw_deg", "distractors"});
  if (root.require("schema_version")) {
    if (auto v = root["schema_version"].as_int(); v && *v != 1)
      root["schema_version"].error("unsupported schema_version " + std::to_string(*v) +
                                   " (this build reads 1)");
  }
  if (root.require("reachable")) read_band(root["reachable"], r.reach_x_m, r.reach_abs_y_m);
  if (root.require("out_of_reach")) read_band(root["out_of_reach"], r.far_x_m, r.far_abs_y_m);
  read_interval(root["mark_yaw_deg"], -360.0, 360.0, kPi / 180.0, r.mark_yaw_rad);
  const ConfigNode d = root["distractors"];
  if (d.present()) {
    read_band(d, r.distractor_x_m, r.distractor_abs_y_m, {"clearance_m"});
    if (d.is_map() && d["clearance_m"].present()) {
      if (auto v = d["clearance_m"].as_number()) {
        if (*v >= 0.0 && *v <= 0.5)
          r.distractor_clearance_m = *v;
        else
          d["clearance_m"].error("must be a number in [0, 0.5]");
      }
    }
  }
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return r;
}

// --- Variations ----------------------------------------------------------------------------

Floor make_floor(FloorKind kind, Rgb c1, Rgb c2, double tile_m) {
  Floor f;
  f.kind = kind;
  for (int i = 0; i < 3; ++i) {
    f.colour[i] = c1[i] / 255.0;
    f.colour2[i] = c2[i] / 255.0;
  }
  f.tile_m = tile_m;
  return f;
}

struct DistractorTemplate {
  const char* name;
  DistractorKind kind;
  Rgb colour;  // 0..255
  Interval size_m;
};
// The colours a red-mark detector can confuse: a bright light-coloured blob (glare), orange and
// pink objects (the colours of configs/worlds/green_carpet_disc.yaml).
const DistractorTemplate kDistractors[] = {
    {"glare", DistractorKind::blob, {255, 250, 235}, {0.05, 0.09}},
    {"orange_ball", DistractorKind::ball, {255, 130, 0}, {0.035, 0.05}},
    {"pink_box", DistractorKind::box, {255, 120, 180}, {0.03, 0.045}},
};

}  // namespace

std::optional<SamplingRegion> load_sampling_region(const std::filesystem::path& file,
                                                   Diagnostics& diagnostics) {
  const auto root = load_yaml_file(file, diagnostics);
  if (!root) return std::nullopt;
  return read_region(*root);
}

std::optional<SamplingRegion> load_sampling_region_text(const std::string& text,
                                                        const std::string& file_label,
                                                        Diagnostics& diagnostics) {
  const auto root = load_yaml_text(text, file_label, diagnostics);
  if (!root) return std::nullopt;
  return read_region(*root);
}

std::filesystem::path default_sampling_region_path() {
  namespace fs = std::filesystem;
  const fs::path relative = fs::path("configs") / "eval" / "reach_mark.yaml";
  if (const char* env = std::getenv("PAWPRINT_SOURCE_DIR"); env != nullptr && *env != '\0')
    return fs::path(env) / relative;
  std::error_code ec;
  for (fs::path dir = fs::read_symlink("/proc/self/exe", ec).parent_path(); !ec && !dir.empty();
       dir = dir.parent_path()) {
    if (fs::exists(dir / relative, ec)) return dir / relative;
    if (dir == dir.parent_path()) break;
  }
  return relative;  // relative to the working directory
}

std::string WorldVariations::to_string() const {
  std::vector<std::string> parts;
  if (floor) parts.emplace_back("floor");
  if (lighting) parts.emplace_back("lighting");
  if (distractors) parts.emplace_back("distractors");
  return parts.empty() ? "none" : join(parts, ",");
}

WorldVariations parse_world_variations(const std::string& list) {
  WorldVariations v;
  std::stringstream in(list);
  std::string word;
  while (std::getline(in, word, ',')) {
    if (word == "floor")
      v.floor = true;
    else if (word == "lighting")
      v.lighting = true;
    else if (word == "distractors")
      v.distractors = true;
    else if (word == "all")
      v.floor = v.lighting = v.distractors = true;
    else if (word != "none" && !word.empty())
      throw std::invalid_argument("--world-variations: '" + word +
                                  "' is not one of floor, lighting, distractors, all, none");
  }
  return v;
}

const std::vector<std::pair<std::string, Floor>>& variation_floors() {
  // The floors of configs/worlds/*.yaml.
  static const std::vector<std::pair<std::string, Floor>> floors{
      {"grey", make_floor(FloorKind::plain, {128, 128, 128}, {128, 128, 128}, 0.1)},
      {"green_carpet", make_floor(FloorKind::carpet, {40, 110, 45}, {25, 80, 30}, 0.004)},
      {"wood", make_floor(FloorKind::wood, {170, 120, 70}, {150, 100, 55}, 0.05)},
      {"checker", make_floor(FloorKind::checker, {150, 150, 150}, {90, 90, 90}, 0.1)},
  };
  return floors;
}

const std::vector<std::pair<std::string, Lighting>>& variation_lightings() {
  // The world files' presets (world.cpp, lighting.preset); the direction is drawn per episode.
  static const std::vector<std::pair<std::string, Lighting>> lightings{
      {"dim", Lighting{{0.3, 0.2, -1.0}, 0.35, 0.12}},
      {"bright", Lighting{{0.3, 0.2, -1.0}, 0.9, 0.35}},
  };
  return lightings;
}

EpisodeSpec sample_episode(std::uint64_t seed, int index, const SamplingRegion& region,
                           double unreachable_share, const WorldVariations& variations,
                           const std::vector<Eigen::Vector2d>& feet_m, double mark_size_m) {
  EpisodeSpec s;
  s.index = index;
  s.sim_seed = seed + static_cast<std::uint64_t>(index);
  {
    // The mark stream (the same draws as the first pawprint eval, so old seeds reproduce).
    std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(index));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    s.reachable = !(u(rng) < unreachable_share);
    const double side = u(rng) < 0.5 ? 1.0 : -1.0;
    if (s.reachable) {
      s.mark_m.x() = region.reach_x_m.draw(u(rng));
      s.mark_m.y() = side * region.reach_abs_y_m.draw(u(rng));
    } else {
      s.mark_m.x() = region.far_x_m.draw(u(rng));
      s.mark_m.y() = side * region.far_abs_y_m.draw(u(rng));
    }
    s.mark_yaw_rad = region.mark_yaw_rad.draw(u(rng));
  }
  // The variation stream: always drawn in full, so each part is the same whichever are on.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), 0x7a1d5u};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&](std::size_t n) {
    return std::min(n - 1, static_cast<std::size_t>(u(rng) * static_cast<double>(n)));
  };
  const std::size_t floor = pick(variation_floors().size());
  const std::size_t lighting = pick(variation_lightings().size());
  const double azimuth = u(rng) * 2.0 * kPi;
  const double tilt = u(rng) * 40.0 * kPi / 180.0;  // from the vertical
  if (variations.floor) s.floor = variation_floors()[floor].first;
  if (variations.lighting) {
    s.lighting = variation_lightings()[lighting].first;
    s.light_direction_m = {std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                           -std::cos(tilt)};
  }
  const std::size_t count = 1 + pick(3);
  for (std::size_t k = 0; k < count; ++k) {
    const DistractorTemplate& t = kDistractors[pick(std::size(kDistractors))];
    const double size = t.size_m.draw(u(rng));
    // Rejection sampling: clear of the mark (its half diagonal) and of every foot.
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double side = u(rng) < 0.5 ? 1.0 : -1.0;
      const Eigen::Vector2d p(region.distractor_x_m.draw(u(rng)),
                              side * region.distractor_abs_y_m.draw(u(rng)));
      const double gap = 0.5 * size + region.distractor_clearance_m;
      bool clear = (p - s.mark_m).norm() > gap + mark_size_m * std::sqrt(0.5);
      for (const Eigen::Vector2d& foot : feet_m)
        clear = clear && (p - foot).norm() > gap + kFootRadiusM;
      if (!clear) continue;
      if (variations.distractors) {
        Distractor d;
        d.name = "eval_" + std::string(t.name) + "_" + std::to_string(k);
        d.kind = t.kind;
        for (int i = 0; i < 3; ++i) d.colour[i] = t.colour[i] / 255.0;
        d.size_m = size;
        d.position_m = p;
        s.distractors.push_back(d);
      }
      break;
    }
  }
  return s;
}

bool in_shard(int index, int shard, int shards) { return index % shards == shard; }

World world_variant(const World& base, const EpisodeSpec& spec) {
  World w = base;
  for (const auto& [name, floor] : variation_floors())
    if (name == spec.floor) w.floor = floor;
  for (const auto& [name, lighting] : variation_lightings()) {
    if (name == spec.lighting) {
      w.lighting = lighting;
      w.lighting.direction = spec.light_direction_m;
    }
  }
  w.distractors.insert(w.distractors.end(), spec.distractors.begin(), spec.distractors.end());
  if (!spec.floor.empty() || !spec.lighting.empty() || !spec.distractors.empty())
    w.name = base.name + "+variant" + std::to_string(spec.index);
  return w;
}

json variation_json(const EpisodeSpec& spec) {
  json v;
  v["floor"] = spec.floor.empty() ? json() : json(spec.floor);
  v["lighting"] = spec.lighting.empty() ? json() : json(spec.lighting);
  v["light_direction"] = spec.lighting.empty()
                             ? json()
                             : json{spec.light_direction_m.x(), spec.light_direction_m.y(),
                                    spec.light_direction_m.z()};
  v["distractors"] = json::array();
  for (const Distractor& d : spec.distractors) {
    v["distractors"].push_back(
        {{"name", d.name},
         {"kind", distractor_kind_name(d.kind)},
         {"colour", {d.colour[0] * 255, d.colour[1] * 255, d.colour[2] * 255}},
         {"size_m", d.size_m},
         {"position_m", {d.position_m.x(), d.position_m.y()}}});
  }
  return v;
}

// --- Report ---------------------------------------------------------------------------------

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

double number_or_nan(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

std::string format_number(const char* format, double v) {
  if (std::isnan(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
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
std::string distractors_key(const json& e) {
  const json w = field(e, "world");
  return std::to_string(w.is_object() && w.contains("distractors") ? w["distractors"].size() : 0);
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

json summarise(const std::vector<json>& episodes, double success_mm) {
  int reachable = 0, successes = 0, far = 0, far_correct = 0, falls = 0;
  std::uint64_t clamped = 0;
  std::vector<double> errors_mm, wall_s, sim_s;
  for (const auto& e : episodes) {
    const bool fell = e["fell"].get<bool>();
    if (fell) ++falls;
    clamped += e.value("clamped_targets", std::uint64_t{0});
    wall_s.push_back(e["wall_time_s"].get<double>());
    sim_s.push_back(e["sim_time_s"].get<double>());
    if (e["expected"] == "succeeded") {
      ++reachable;
      const json& d = e["paw_to_mark_m"];
      if (e["outcome"] == "succeeded" && d.is_number() && d.get<double>() * 1e3 <= success_mm &&
          !fell)
        ++successes;
      if (d.is_number()) errors_mm.push_back(d.get<double>() * 1e3);
    } else {
      ++far;
      if (e["outcome"] == "unreachable") ++far_correct;
    }
  }
  json s;
  s["episodes"] = episodes.size();
  s["reachable_episodes"] = reachable;
  s["successes"] = successes;
  s["success_rate"] = reachable ? json(static_cast<double>(successes) / reachable) : json();
  s["success_mm"] = success_mm;
  s["error_mm"] = {{"median", percentile(errors_mm, 0.5)},
                   {"p95", percentile(errors_mm, 0.95)},
                   {"max", percentile(errors_mm, 1.0)}};
  s["unreachable_episodes"] = far;
  s["unreachable_correct"] = far_correct;
  s["unreachable_correct_rate"] = far ? json(static_cast<double>(far_correct) / far) : json();
  s["falls"] = falls;
  s["clamped_targets"] = clamped;
  s["sim_time_s"] = {{"median", percentile(sim_s, 0.5)}, {"max", percentile(sim_s, 1.0)}};
  s["wall_time_s"] = {{"median", percentile(wall_s, 0.5)}, {"max", percentile(wall_s, 1.0)}};
  return s;
}

json check_targets(const json& s, const Targets& t) {
  const bool has_reachable = s["reachable_episodes"].get<int>() > 0;
  auto at_most = [&](const json& v, double bound) -> json {
    if (!has_reachable) return json();  // n/a
    return v.is_number() && v.get<double>() <= bound;
  };
  json out = json::array();
  out.push_back(
      {{"name", "success on reachable marks"},
       {"value", s["success_rate"]},
       {"bound", ">= " + format_number("%.0f %%", 100 * t.min_success_rate)},
       {"pass", has_reachable ? json(s["success_rate"].get<double>() >= t.min_success_rate - 1e-12)
                              : json()}});
  out.push_back({{"name", "error median (mm)"},
                 {"value", s["error_mm"]["median"]},
                 {"bound", "<= " + format_number("%.1f mm", t.max_median_mm)},
                 {"pass", at_most(s["error_mm"]["median"], t.max_median_mm)}});
  out.push_back({{"name", "error p95 (mm)"},
                 {"value", s["error_mm"]["p95"]},
                 {"bound", "<= " + format_number("%.1f mm", t.max_p95_mm)},
                 {"pass", at_most(s["error_mm"]["p95"], t.max_p95_mm)}});
  out.push_back({{"name", "falls"},
                 {"value", s["falls"]},
                 {"bound", "<= " + std::to_string(t.max_falls)},
                 {"pass", s["falls"].get<int>() <= t.max_falls}});
  const bool has_far = s["unreachable_episodes"].get<int>() > 0;
  out.push_back({{"name", "correct `unreachable`"},
                 {"value", s["unreachable_correct_rate"]},
                 {"bound", ">= " + format_number("%.0f %%", 100 * t.min_unreachable_correct_rate)},
                 {"pass", has_far ? json(s["unreachable_correct_rate"].get<double>() >=
                                         t.min_unreachable_correct_rate - 1e-12)
                                  : json()}});
  out.push_back({{"name", "joint targets clamped by the backend"},
                 {"value", s["clamped_targets"]},
                 {"bound", "<= " + std::to_string(t.max_clamped_targets)},
                 {"pass", s["clamped_targets"].get<std::uint64_t>() <= t.max_clamped_targets}});
  return out;
}

StartGeometry start_geometry(const std::filesystem::path& config) {
  SimClock clock;
  auto pipeline = load_pipeline(config, clock);
  Simulator* s = simulator_of(*pipeline);
  if (s == nullptr)
    throw std::invalid_argument(config.string() + ": eval needs backend: { plugin: mujoco_sim }");
  if (s->world().marks.empty())
    throw std::invalid_argument(config.string() + ": the simulator world has no mark");
  StartGeometry g;
  for (const PawTruth& paw : s->paw_truth()) g.feet_m.push_back(paw.ball_centre_m.head<2>());
  g.mark_size_m = s->world().marks.front().size_m;
  return g;
}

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
    c["targets"] = check_targets(c["summary"], targets);
    for (const auto& t : c["targets"])
      if (t["pass"].is_boolean() && !t["pass"].get<bool>()) all_pass = false;
    c["by_floor"] = breakdown(mine, success_mm, floor_key);
    c["by_lighting"] = breakdown(mine, success_mm, lighting_key);
    c["by_distractors"] = breakdown(mine, success_mm, distractors_key);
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

namespace {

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
