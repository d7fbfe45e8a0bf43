// SPDX-License-Identifier: Apache-2.0
// `pawprint eval --config C [--config C2 ...] --episodes N --seed S [--world-variations LIST]
//                [--region FILE] [--shard I/N] [--out DIR]`
// runs N episodes under every config on the simulator (run_episode), each with the world's first
// mark placed from (seed, index) in the region file's reachable band or, for a share
// (--unreachable-share), out of reach, where the right outcome is `unreachable`; the world varies
// per episode (floor, lighting, distractors) when asked. Every config sees the same marks and
// worlds. Writes DIR/eval.json and DIR/eval.md: per configuration the summary, the reach
// mission's targets (docs/background.md §10) with pass/fail, and the breakdown by floor,
// lighting and distractors.
// `pawprint eval merge A.json B.json... [--out DIR]` joins shard reports into one.
// Exit 0 when every target passes, 1 when one fails, 2 for bad options, config or reports.
// Sampling, variations and the report live in sim/include/pawprint/sim/eval/ (sampling, statistics,
// report).
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>

#include "command.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/sim/episode.hpp"
#include "pawprint/sim/eval/report.hpp"
#include "pawprint/sim/eval/sampling.hpp"
#include "pawprint/sim/eval/statistics.hpp"
#include "pawprint/skills/reach_report.hpp"
#include "pawprint/skills/reach_zone.hpp"
#include "pawprint/vision/image_io.hpp"
#include "progress_bar.hpp"

namespace {

using nlohmann::json;
namespace sim = pawprint::sim;

struct Options {
  std::vector<std::string> configs;
  int episodes = 10;
  std::uint64_t seed = 1;
  std::string shard = "0/1";
  std::string out = "out/eval";
  std::string world_variations = "none";
  std::string region;
  double unreachable_share = 0.2;
  double success_mm = 10.0;
  double max_time_s = 60.0;
  std::vector<std::string> merge_inputs;
};

json region_json(const sim::SamplingRegion& r) {
  auto interval = [](const sim::Interval& i, double scale = 1.0) {
    return json{i.lo * scale, i.hi * scale};
  };
  const json reachable =
      r.zone
          ? json{{"zone",
                  {{"posture", r.zone->posture},
                   {"cell_mm", r.zone->cell_m * 1e3},
                   {"mark_size_m", r.zone->mark_size_m > 0 ? json(r.zone->mark_size_m) : json()}}}}
          : json{{"x_m", interval(r.reach_x_m)}, {"abs_y_m", interval(r.reach_abs_y_m)}};
  return {{"file", r.source.string()},
          {"reachable", reachable},
          {"near_miss", {{"share", r.near_miss_share}, {"within_m", r.near_miss_within_m}}},
          {"out_of_reach", {{"x_m", interval(r.far_x_m)}, {"abs_y_m", interval(r.far_abs_y_m)}}},
          {"mark_yaw_deg", interval(r.mark_yaw_rad, 180.0 / M_PI)},
          {"distractors",
           {{"x_m", interval(r.distractor_x_m)},
            {"abs_y_m", interval(r.distractor_abs_y_m)},
            {"clearance_m", r.distractor_clearance_m}}}};
}

/// The zone picture of each config with its marks coloured by outcome: eval.png for the first,
/// eval_<config stem>.png for the others; the file names go into report["zones"].
void draw_pictures(json& report, const std::map<std::string, sim::SamplingZone>& zones,
                   const std::string& out) {
  std::filesystem::create_directories(out);
  bool first = true;
  for (const auto& config : report["configs"]) {
    const std::string name = config.get<std::string>();
    const auto it = zones.find(name);
    if (it == zones.end()) continue;
    const std::string file =
        first ? "eval.png" : "eval_" + std::filesystem::path(name).stem().string() + ".png";
    first = false;
    const sim::SamplingZone& z = it->second;
    const auto markers = sim::outcome_markers(report, name, z.world_offset_m);
    try {
      pawprint::vision::write_image(std::filesystem::path(out) / file,
                                    pawprint::skills::draw_reach_zone(z.zone, {}, markers));
      report["zones"][name]["picture"] = file;
    } catch (const std::exception& e) {
      std::cerr << "eval: the zone picture " << file << " was not written: " << e.what() << "\n";
    }
  }
}

json zone_json(const sim::SamplingZone& z) {
  json paws = json::array();
  for (std::size_t k = 0; k < 2; ++k)
    paws.push_back({{"leg", std::string(pawprint::leg_name(z.zone.paws[k].leg))},
                    {"usable_cm2", z.zone.paws[k].usable_cm2},
                    {"usable_cells", z.paws[k].usable.size()},
                    {"median_x_m", z.paws[k].median_x_m},
                    {"median_abs_y_m", z.paws[k].median_abs_y_m}});
  const Eigen::Vector2d contacts = 0.5 * (z.zone.paws[0].contact_m + z.zone.paws[1].contact_m);
  return {{"posture", z.zone.posture},
          {"world_offset_m", {z.world_offset_m.x(), z.world_offset_m.y()}},
          {"front_contacts_mean_m", {contacts.x(), contacts.y()}},
          {"paws", paws}};
}

void write_reports(const json& report, const std::string& out) {
  std::filesystem::create_directories(out);
  const std::string md = sim::report_markdown(report);
  std::ofstream(std::filesystem::path(out) / "eval.json") << report.dump(2) << "\n";
  std::ofstream(std::filesystem::path(out) / "eval.md") << md;
  std::cout << md << "\nwritten: " << out << "/eval.json, " << out << "/eval.md\n";
  if (!report["targets_passed"].get<bool>())
    throw pawprint::cli::CommandExit{1, "eval: a target failed (see the report)"};
}

/// Where each config's paws start and, when the region has a zone reference, its sampling
/// zone. Throws ConfigError or std::invalid_argument (naming the config).
void zones_of(const std::vector<std::string>& configs, const sim::SamplingRegion& region,
              std::map<std::string, sim::StartGeometry>& starts,
              std::map<std::string, sim::SamplingZone>& zones) {
  for (const std::string& config : configs) {
    try {
      starts[config] = sim::start_geometry(config);
      if (region.zone) zones[config] = sim::sampling_zone_for(config, region, starts[config]);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(config + ": " + err.what());
    }
  }
}

void run_eval(const Options& o) {
  int shard = 0, shards = 1;
  if (std::sscanf(o.shard.c_str(), "%d/%d", &shard, &shards) != 2 || shards < 1 || shard < 0 ||
      shard >= shards) {
    throw pawprint::cli::CommandExit{2, "--shard needs I/N with 0 <= I < N, e.g. 0/4"};
  }
  sim::WorldVariations variations;
  try {
    variations = sim::parse_world_variations(o.world_variations);
  } catch (const std::invalid_argument& e) {
    throw pawprint::cli::CommandExit{2, e.what()};
  }
  const std::filesystem::path region_file =
      o.region.empty() ? sim::default_sampling_region_path() : std::filesystem::path(o.region);
  pawprint::Diagnostics d;
  const auto region = sim::load_sampling_region(region_file, d);
  if (!region) throw pawprint::cli::CommandExit{2, d.to_string()};

  // Per config: where its paws start and, with a zone reference, its zone (computed once).
  std::map<std::string, sim::StartGeometry> starts;
  std::map<std::string, sim::SamplingZone> zones;
  try {
    zones_of(o.configs, *region, starts, zones);
  } catch (const std::exception& err) {
    throw pawprint::cli::CommandExit{2, err.what()};
  }

  std::vector<int> indices;
  for (int i = 0; i < o.episodes; ++i)
    if (sim::in_shard(i, shard, shards)) indices.push_back(i);
  pawprint::cli::ProgressBar bar("eval", static_cast<long>(indices.size() * o.configs.size()));
  long done = 0;
  json episodes = json::array();
  for (const int i : indices) {
    for (const std::string& config : o.configs) {
      const sim::StartGeometry& start = starts.at(config);
      const auto zone = zones.find(config);
      const sim::EpisodeSpec spec =
          sim::sample_episode(o.seed, i, *region, o.unreachable_share, variations, start.feet_m,
                              start.mark_size_m, zone == zones.end() ? nullptr : &zone->second);
      sim::EpisodeOptions e;
      e.probe = pawprint::skills::reach_report();
      e.max_time_s = o.max_time_s;
      e.mark_position_m = spec.mark_m;
      e.mark_yaw_rad = spec.mark_yaw_rad;
      e.seed = spec.sim_seed;
      if (zone != zones.end()) {
        // Laid by the robot as it stands (its front paws move in the posture transition).
        e.lay_mark_in_stance = [&spec, &z = zone->second](const std::array<Eigen::Vector2d, 2>& p) {
          return sim::lay_in_stance(spec, z, p);
        };
        // The second marks too, each at its drawn place relative to the paws.
        e.lay_other_marks_in_stance = [&spec,
                                       &z = zone->second](const std::array<Eigen::Vector2d, 2>& p) {
          std::vector<sim::LaidMark> laid;
          for (std::size_t k = 0; k < spec.second_marks.size(); ++k) {
            const sim::EpisodeSpec::SecondMark& second = spec.second_marks[k];
            const auto [at, yaw] = sim::lay_in_stance(second.position_m, second.yaw_rad, z, p);
            laid.push_back({sim::kSecondMarkPrefix + std::to_string(k), at, yaw});
          }
          return laid;
        };
      }
      if (variations.any())
        e.world_variant = [&spec](const sim::Simulator& s) {
          return sim::world_variant(s.world(), spec);
        };
      sim::EpisodeResult r;
      try {
        r = sim::run_episode(config, e);
      } catch (const pawprint::ConfigError& err) {
        throw pawprint::cli::CommandExit{2, err.what()};
      } catch (const std::invalid_argument& err) {
        throw pawprint::cli::CommandExit{2, err.what()};
      }
      episodes.push_back(
          sim::episode_record(spec, config, r, zone == zones.end() ? nullptr : &zone->second));
      bar.tick(++done);
    }
  }
  bar.finish();
  json report;
  report["configs"] = o.configs;
  report["seed"] = o.seed;
  report["episodes_requested"] = o.episodes;
  report["shard"] = o.shard;
  report["success_mm"] = o.success_mm;
  report["unreachable_share"] = o.unreachable_share;
  report["max_time_s"] = o.max_time_s;
  report["world_variations"] = variations.to_string();
  report["region"] = region_json(*region);
  report["episodes"] = episodes;
  for (const auto& [config, z] : zones) report["zones"][config] = zone_json(z);
  sim::complete_report(report);
  draw_pictures(report, zones, o.out);
  write_reports(report, o.out);
}

void merge(const Options& o) {
  std::vector<json> reports;
  for (const auto& file : o.merge_inputs) {
    std::ifstream in(file);
    json r;
    try {
      in >> r;
    } catch (const std::exception& e) {
      throw pawprint::cli::CommandExit{2, file + ": not a pawprint eval report: " + e.what()};
    }
    reports.push_back(r);
  }
  json merged;
  try {
    merged = sim::merge_reports(reports, o.merge_inputs);
  } catch (const std::exception& e) {
    throw pawprint::cli::CommandExit{2, e.what()};
  }
  // A shard's picture holds only its own marks (and lies in its own folder).
  if (merged.contains("zones"))
    for (auto& [config, z] : merged["zones"].items()) z.erase("picture");
  // The zone pictures with every shard's marks: the zones computed again from the configs and
  // the sampling region the report names (paths as the eval was run; none drawn if they do not
  // load here).
  try {
    pawprint::Diagnostics d;
    const auto region = sim::load_sampling_region(merged["region"]["file"].get<std::string>(), d);
    if (!region) throw std::invalid_argument(d.to_string());
    std::map<std::string, sim::StartGeometry> starts;
    std::map<std::string, sim::SamplingZone> zones;
    zones_of(merged["configs"].get<std::vector<std::string>>(), *region, starts, zones);
    for (auto it = zones.begin(); it != zones.end();) {  // the zone the episodes came from?
      const json& sampled = merged["zones"][it->first]["paws"];
      bool same = true;
      for (std::size_t k = 0; k < 2; ++k) {
        const double then = sampled.at(k).at("usable_cm2").get<double>();
        const double now = it->second.zone.paws[k].usable_cm2;
        if (std::fabs(then - now) > 1e-6) {
          std::cerr << "eval merge: no zone picture for " << it->first
                    << ": its zone is not the one the eval sampled from (" << now << " against "
                    << then << " cm2): the config changed since\n";
          same = false;
          break;
        }
      }
      it = same ? std::next(it) : zones.erase(it);
    }
    draw_pictures(merged, zones, o.out);
  } catch (const std::exception& e) {
    std::cerr << "eval merge: no zone picture drawn: " << e.what() << "\n";
  }
  write_reports(merged, o.out);
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Run many simulated episodes (random marks, varied worlds) per config; report");
  cmd->add_option("--config", o->configs, "Config (backend mujoco_sim); repeat to compare configs")
      ->check(CLI::ExistingFile);
  cmd->add_option("--episodes", o->episodes, "Number of episodes per config (over all shards)");
  cmd->add_option("--seed", o->seed, "Seed of the marks, the world variations and the simulator");
  cmd->add_option("--world-variations", o->world_variations,
                  "What varies per episode: floor,lighting,distractors (any), all or none");
  cmd->add_option("--region", o->region,
                  "Sampling region file (default configs/eval/reach_mark.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--shard", o->shard, "Run slice I of N (episodes with index % N == I)");
  cmd->add_option("--out", o->out, "Folder for eval.json and eval.md");
  cmd->add_option("--unreachable-share", o->unreachable_share, "Share of marks out of reach")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--success-mm", o->success_mm, "Paw-to-mark distance that counts as success");
  cmd->add_option("--max-time-s", o->max_time_s, "Simulated seconds per episode");
  CLI::App* m = cmd->add_subcommand("merge", "Join shard reports (eval.json files) into one");
  m->add_option("reports", o->merge_inputs, "eval.json files")
      ->required()
      ->check(CLI::ExistingFile);
  m->add_option("--out", o->out, "Folder for the merged eval.json and eval.md");
  m->callback([o] { merge(*o); });
  cmd->callback([o, cmd] {
    if (cmd->got_subcommand("merge")) return;
    if (o->configs.empty()) throw pawprint::cli::CommandExit{2, "eval needs --config CONFIG"};
    if (o->episodes < 0) throw pawprint::cli::CommandExit{2, "--episodes must be >= 0"};
    run_eval(*o);
  });
}

}  // namespace

PAWPRINT_CLI_COMMAND(eval, setup);
