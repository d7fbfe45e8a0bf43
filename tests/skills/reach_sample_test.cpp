// SPDX-License-Identifier: Apache-2.0
// The reach mission's CI sample (docs/background.md §10): a deterministic batch of the main job
// (configs/reach_mark.yaml) on the simulator, judged by the simulator's ground truth, against the
// issue-14 targets (statistics.hpp Targets), with marks drawn from the reach zone of
// configs/eval/reach_mark.yaml (reach_stance), a share just outside it and far marks.
//
// Asserted (must hold on every run): no claimed success that missed, every far mark
// `unreachable`, no falls, no clamped joint targets. NOT YET MET, so only printed (issue 14 stays
// open; docs/reach_mark.md "Not done yet"): success inside the zone ≥ 99 %, median ≤ 3 mm, p95 ≤
// 6 mm, every near miss `unreachable`, the quarters at 99 ± 2 %, simulated time median ≤ 25 s.
// Measured on seed 2 (2026-12-17): 4 of 5 zone marks within 10 mm (the fifth ended `lost`), 2
// of 3 near misses `unreachable` (the third was reached), both far marks `unreachable`.
//
// The episodes are `pawprint eval`'s (evaluation.hpp: the same region file, draw per (seed,
// index), episode records and target checks), so this is `pawprint eval --config
// configs/reach_mark.yaml --episodes 10 --seed 2` with the 200-episode minimum lowered to 10.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "pawprint/sim/episode.hpp"
#include "pawprint/sim/eval/report.hpp"
#include "pawprint/sim/eval/sampling.hpp"
#include "pawprint/sim/eval/statistics.hpp"
#include "pawprint/skills/reach_report.hpp"

namespace pawprint::sim {
namespace {

TEST(ReachCiSample, TenZoneEpisodesNeverClaimAMissFallOrClamp) {
  const std::string config = std::string(PAWPRINT_SOURCE_DIR) + "/configs/reach_mark.yaml";
  const std::uint64_t seed = 2;  // its first 10 draws hold 2 out-of-reach marks
  Diagnostics d;
  const auto region = load_sampling_region(default_sampling_region_path(), d);
  ASSERT_TRUE(region) << d.to_string();
  const StartGeometry start = start_geometry(config);
  ASSERT_TRUE(region->zone) << "the shipped region draws from the reach zone";
  const SamplingZone zone = sampling_zone_for(config, *region, start);
  nlohmann::json report;
  report["configs"] = {config};
  report["success_mm"] = 10.0;
  report["episodes"] = nlohmann::json::array();
  int reachable = 0, far = 0;
  for (int i = 0; i < 10; ++i) {
    const EpisodeSpec spec = sample_episode(seed, i, *region, 0.2, WorldVariations{}, start.feet_m,
                                            start.mark_size_m, &zone);
    EpisodeOptions o;
    o.probe = skills::reach_report();
    o.max_time_s = 40.0;
    o.mark_position_m = spec.mark_m;
    o.mark_yaw_rad = spec.mark_yaw_rad;
    o.seed = spec.sim_seed;
    o.lay_mark_in_stance = [&](const std::array<Eigen::Vector2d, 2>& paws) {
      return lay_in_stance(spec, zone, paws);
    };
    const EpisodeResult r = run_episode(config, o);
    report["episodes"].push_back(episode_record(spec, config, r, &zone));
    (spec.reachable ? reachable : far)++;
    std::printf("[ episode  ] %d: mark (%.3f, %.3f) %s %s: %s, %.1f mm\n", i, spec.mark_m.x(),
                spec.mark_m.y(), mark_kind_name(spec.kind).c_str(), spec.quarter.c_str(),
                r.outcome.c_str(), r.paw_to_mark_m.value_or(-1e-3) * 1e3);
  }
  ASSERT_GE(reachable, 5) << "the draw must give reachable marks";
  ASSERT_GE(far, 1) << "the draw must give an out-of-reach mark";
  Targets targets;
  targets.min_episodes = 10;
  complete_report(report, targets);
  const nlohmann::json& mine = report["by_config"][config];
  std::printf("%s\n", mine["summary"].dump(2).c_str());
  const std::set<std::string> asserted = {"claimed successes that missed",
                                          "correct `unreachable` far out of reach", "falls",
                                          "joint targets clamped by the backend"};
  std::set<std::string> seen;
  for (const nlohmann::json& t : mine["targets"]) {
    const std::string name = t["name"].get<std::string>();
    if (asserted.count(name) != 0) {
      seen.insert(name);
      EXPECT_EQ(t["pass"], true) << t.dump();
    } else if (t["pass"] == false) {
      std::printf("[ gap      ] not yet met: %s\n", t.dump().c_str());
    }
  }
  EXPECT_EQ(seen, asserted) << "every asserted target must be judged by this draw";
}

}  // namespace
}  // namespace pawprint::sim
