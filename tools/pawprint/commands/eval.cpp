// SPDX-License-Identifier: Apache-2.0
// `pawprint eval --config CONFIG --episodes N --seed S [--shard I/N] [--out DIR]` runs episodes
// of a config on the simulator (run_episode), each with the world's first mark placed at random:
// most inside the region the reach stance can see and reach, a share (--unreachable-share) far
// out of reach, where the right outcome is `unreachable`. Writes DIR/eval.json and DIR/eval.md:
// success rate (paw contact point within --success-mm of the mark centre), error median / p95 /
// max, correct unreachable outcomes, falls, time per episode.
// `pawprint eval merge A.json B.json... [--out DIR]` joins shard reports into one.
// Exit 0 when the run finished (whatever the numbers), 2 for bad options or config.
//
// Not yet: world variations (floor, lighting, distractors) and the per-configuration breakdown
// of issue 7; the sampling region is fixed (see kReach* below).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>

#include "command.hpp"
#include "episode.hpp"
#include "pawprint/core/errors.hpp"

namespace {

using nlohmann::json;

// Where marks are placed (world frame, robot at the origin facing +x): the band in front of each
// front paw that the crouched stance of behaviors/reach_mark.yaml both sees and reaches, and a
// band well beyond any reach.
constexpr double kReachXMin = 0.10, kReachXMax = 0.112;
constexpr double kReachAbsYMin = 0.038, kReachAbsYMax = 0.055;
constexpr double kFarXMin = 0.28, kFarXMax = 0.36, kFarAbsYMax = 0.08;

struct Options {
  std::string config;
  int episodes = 10;
  std::uint64_t seed = 1;
  std::string shard = "0/1";
  std::string out = "out/eval";
  double unreachable_share = 0.2;
  double success_mm = 10.0;
  double max_time_s = 60.0;
  std::vector<std::string> merge_inputs;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double k = p * (v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(k));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (k - i) * (v[j] - v[i]);
}

json summarise(const json& episodes, double success_mm) {
  int reachable = 0, successes = 0, far = 0, far_correct = 0, falls = 0;
  std::vector<double> errors_mm, wall_s, sim_s;
  for (const auto& e : episodes) {
    if (e["fell"].get<bool>()) ++falls;
    wall_s.push_back(e["wall_time_s"].get<double>());
    sim_s.push_back(e["sim_time_s"].get<double>());
    if (e["expected"] == "succeeded") {
      ++reachable;
      const bool hit = e["outcome"] == "succeeded" && !e["paw_to_mark_m"].is_null() &&
                       e["paw_to_mark_m"].get<double>() * 1e3 <= success_mm &&
                       !e["fell"].get<bool>();
      if (hit) ++successes;
      if (!e["paw_to_mark_m"].is_null())
        errors_mm.push_back(e["paw_to_mark_m"].get<double>() * 1e3);
    } else {
      ++far;
      if (e["outcome"] == "unreachable") ++far_correct;
    }
  }
  json s;
  s["episodes"] = episodes.size();
  s["reachable_episodes"] = reachable;
  s["success_rate"] = reachable ? static_cast<double>(successes) / reachable : 0.0;
  s["success_mm"] = success_mm;
  s["error_mm"] = {
      {"median", percentile(errors_mm, 0.5)},
      {"p95", percentile(errors_mm, 0.95)},
      {"max",
       errors_mm.empty() ? std::nan("") : *std::max_element(errors_mm.begin(), errors_mm.end())}};
  s["unreachable_episodes"] = far;
  s["unreachable_correct_rate"] = far ? static_cast<double>(far_correct) / far : 1.0;
  s["falls"] = falls;
  s["sim_time_s"] = {{"median", percentile(sim_s, 0.5)}, {"max", percentile(sim_s, 1.0)}};
  s["wall_time_s"] = {{"median", percentile(wall_s, 0.5)}, {"max", percentile(wall_s, 1.0)}};
  return s;
}

std::string markdown(const json& report) {
  const json& s = report["summary"];
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "# pawprint eval: %s\n\n"
                "| metric | value |\n|---|---|\n"
                "| episodes | %d (%d reachable, %d out of reach) |\n"
                "| success (≤ %.0f mm, no fall) | %.1f %% |\n"
                "| error median / p95 / max | %.1f / %.1f / %.1f mm |\n"
                "| correct `unreachable` | %.1f %% |\n"
                "| falls | %d |\n"
                "| simulated time per episode, median / max | %.1f / %.1f s |\n"
                "| wall time per episode, median / max | %.1f / %.1f s |\n",
                report["config"].get<std::string>().c_str(), s["episodes"].get<int>(),
                s["reachable_episodes"].get<int>(), s["unreachable_episodes"].get<int>(),
                s["success_mm"].get<double>(), 100.0 * s["success_rate"].get<double>(),
                s["error_mm"]["median"].get<double>(), s["error_mm"]["p95"].get<double>(),
                s["error_mm"]["max"].get<double>(),
                100.0 * s["unreachable_correct_rate"].get<double>(), s["falls"].get<int>(),
                s["sim_time_s"]["median"].get<double>(), s["sim_time_s"]["max"].get<double>(),
                s["wall_time_s"]["median"].get<double>(), s["wall_time_s"]["max"].get<double>());
  return buf;
}

void write_reports(const json& report, const std::string& out) {
  std::filesystem::create_directories(out);
  std::ofstream(std::filesystem::path(out) / "eval.json") << report.dump(2) << "\n";
  std::ofstream(std::filesystem::path(out) / "eval.md") << markdown(report);
  std::cout << markdown(report) << "\nwritten: " << out << "/eval.json, " << out << "/eval.md\n";
}

void run_eval(const Options& o) {
  int shard = 0, shards = 1;
  if (std::sscanf(o.shard.c_str(), "%d/%d", &shard, &shards) != 2 || shards < 1 || shard < 0 ||
      shard >= shards) {
    throw pawprint::cli::CommandExit{2, "--shard needs I/N with 0 <= I < N, e.g. 0/4"};
  }
  json episodes = json::array();
  for (int i = 0; i < o.episodes; ++i) {
    if (i % shards != shard) continue;
    // Every episode's draw depends only on (seed, index): shards reproduce the same episodes.
    std::mt19937_64 rng(o.seed * 1000003ULL + static_cast<std::uint64_t>(i));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const bool far = u(rng) < o.unreachable_share;
    const double side = u(rng) < 0.5 ? 1.0 : -1.0;
    Eigen::Vector2d mark;
    if (far) {
      mark = {kFarXMin + u(rng) * (kFarXMax - kFarXMin), side * u(rng) * kFarAbsYMax};
    } else {
      mark = {kReachXMin + u(rng) * (kReachXMax - kReachXMin),
              side * (kReachAbsYMin + u(rng) * (kReachAbsYMax - kReachAbsYMin))};
    }
    pawprint::sim::EpisodeOptions e;
    e.max_time_s = o.max_time_s;
    e.mark_position_m = mark;
    e.mark_yaw_rad = u(rng) * M_PI / 2.0;
    e.seed = o.seed + static_cast<std::uint64_t>(i);
    pawprint::sim::EpisodeResult r;
    try {
      r = pawprint::sim::run_episode(o.config, e);
    } catch (const pawprint::ConfigError& err) {
      throw pawprint::cli::CommandExit{2, err.what()};
    } catch (const std::invalid_argument& err) {
      throw pawprint::cli::CommandExit{2, err.what()};
    }
    json j;
    j["index"] = i;
    j["expected"] = far ? "unreachable" : "succeeded";
    j["mark_m"] = {mark.x(), mark.y()};
    j["outcome"] = r.outcome;
    j["reason"] = r.reason;
    j["paw"] = r.leg ? json(std::string(pawprint::leg_name(*r.leg))) : json();
    j["paw_to_mark_m"] = r.paw_to_mark_m ? json(*r.paw_to_mark_m) : json();
    j["locate_error_m"] = r.locate_error_m ? json(*r.locate_error_m) : json();
    j["fell"] = r.fell;
    j["sim_time_s"] = r.sim_time_s;
    j["wall_time_s"] = r.wall_time_s;
    episodes.push_back(j);
    std::fprintf(stderr, "\r[%d/%d] %-12s %s", i + 1, o.episodes, r.outcome.c_str(),
                 r.paw_to_mark_m
                     ? (std::to_string(*r.paw_to_mark_m * 1e3).substr(0, 5) + " mm").c_str()
                     : "");
    std::fflush(stderr);
  }
  std::fprintf(stderr, "\n");
  json report;
  report["config"] = o.config;
  report["seed"] = o.seed;
  report["episodes_requested"] = o.episodes;
  report["shard"] = o.shard;
  report["success_mm"] = o.success_mm;
  report["episodes"] = episodes;
  report["summary"] = summarise(episodes, o.success_mm);
  write_reports(report, o.out);
}

void merge(const Options& o) {
  json all = json::array();
  json first;
  for (const auto& file : o.merge_inputs) {
    std::ifstream in(file);
    json r;
    try {
      in >> r;
    } catch (const std::exception& e) {
      throw pawprint::cli::CommandExit{2, file + ": not a pawprint eval report: " + e.what()};
    }
    if (first.is_null()) first = r;
    for (const auto& e : r["episodes"]) all.push_back(e);
  }
  std::sort(all.begin(), all.end(),
            [](const json& a, const json& b) { return a["index"] < b["index"]; });
  json report = first;
  report["shard"] = "merged";
  report["episodes"] = all;
  report["summary"] = summarise(all, first["success_mm"].get<double>());
  write_reports(report, o.out);
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("eval", "Run many simulated episodes with random marks; report");
  cmd->add_option("--config", o->config, "Config (backend mujoco_sim)")->check(CLI::ExistingFile);
  cmd->add_option("--episodes", o->episodes, "Number of episodes (over all shards)");
  cmd->add_option("--seed", o->seed, "Seed of the mark placement and the simulator");
  cmd->add_option("--shard", o->shard, "Run slice I of N (episodes with index % N == I)");
  cmd->add_option("--out", o->out, "Folder for eval.json and eval.md");
  cmd->add_option("--unreachable-share", o->unreachable_share, "Share of marks out of reach");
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
    if (o->config.empty()) throw pawprint::cli::CommandExit{2, "eval needs --config CONFIG"};
    run_eval(*o);
  });
}

}  // namespace

PAWPRINT_CLI_COMMAND(eval, setup);
