// SPDX-License-Identifier: Apache-2.0
// pawprint eval's reusable parts (evaluation.hpp): the episode sampling is a pure function of
// (seed, index, region); shards partition a run; the region file is validated; shard reports
// merge into the same breakdown as one run; targets fail when a bound is broken; and a world
// variation really changes what the head camera sees.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "pawprint/sim/episode.hpp"
#include "pawprint/sim/eval/report.hpp"
#include "pawprint/sim/eval/sampling.hpp"
#include "pawprint/sim/eval/statistics.hpp"
#include "pawprint/skills/reach_report.hpp"

namespace pawprint::sim {
namespace {

using nlohmann::json;

const std::string kSource = PAWPRINT_SOURCE_DIR;
// Paws of a standing ERS-7 (roughly; only used as keep-out centres here).
const std::vector<Eigen::Vector2d> kFeet{{0.09, 0.07}, {0.09, -0.07}, {-0.1, 0.07}, {-0.1, -0.07}};
const WorldVariations kAll{true, true, true};

void expect_same(const EpisodeSpec& a, const EpisodeSpec& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.reachable, b.reachable);
  EXPECT_EQ(a.mark_m, b.mark_m);
  EXPECT_EQ(a.mark_yaw_rad, b.mark_yaw_rad);
  EXPECT_EQ(a.sim_seed, b.sim_seed);
  EXPECT_EQ(a.floor, b.floor);
  EXPECT_EQ(a.lighting, b.lighting);
  EXPECT_EQ(a.light_direction_m, b.light_direction_m);
  ASSERT_EQ(a.distractors.size(), b.distractors.size());
  for (std::size_t i = 0; i < a.distractors.size(); ++i) {
    EXPECT_EQ(a.distractors[i].name, b.distractors[i].name);
    EXPECT_EQ(a.distractors[i].position_m, b.distractors[i].position_m);
    EXPECT_EQ(a.distractors[i].size_m, b.distractors[i].size_m);
  }
}

TEST(EvalSampling, SameSeedAndIndexGiveTheSameEpisode) {
  const SamplingRegion region;
  for (int i = 0; i < 20; ++i)
    expect_same(sample_episode(7, i, region, 0.2, kAll, kFeet, 0.04),
                sample_episode(7, i, region, 0.2, kAll, kFeet, 0.04));
  // Another seed moves the marks.
  int moved = 0;
  for (int i = 0; i < 20; ++i)
    moved += sample_episode(7, i, region, 0.2, kAll, kFeet, 0.04).mark_m !=
             sample_episode(8, i, region, 0.2, kAll, kFeet, 0.04).mark_m;
  EXPECT_GE(moved, 19);
}

TEST(EvalSampling, MarksDoNotDependOnTheVariations) {
  const SamplingRegion region;
  for (int i = 0; i < 20; ++i) {
    const EpisodeSpec plain = sample_episode(3, i, region, 0.2, {}, kFeet, 0.04);
    const EpisodeSpec varied = sample_episode(3, i, region, 0.2, kAll, kFeet, 0.04);
    EXPECT_EQ(plain.mark_m, varied.mark_m);
    EXPECT_EQ(plain.reachable, varied.reachable);
    EXPECT_TRUE(plain.floor.empty() && plain.lighting.empty() && plain.distractors.empty());
    // One part on gives that part exactly as with all on.
    const EpisodeSpec floor_only =
        sample_episode(3, i, region, 0.2, {true, false, false}, kFeet, 0.04);
    EXPECT_EQ(floor_only.floor, varied.floor);
    EXPECT_TRUE(floor_only.lighting.empty() && floor_only.distractors.empty());
  }
}

TEST(EvalSampling, MarksAndDistractorsStayInTheirRegions) {
  SamplingRegion region;
  int far = 0;
  std::set<std::string> floors, lightings;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const EpisodeSpec s = sample_episode(11, i, region, 0.25, kAll, kFeet, 0.04);
    const Interval& x = s.reachable ? region.reach_x_m : region.far_x_m;
    const Interval& y = s.reachable ? region.reach_abs_y_m : region.far_abs_y_m;
    EXPECT_GE(s.mark_m.x(), x.lo);
    EXPECT_LE(s.mark_m.x(), x.hi);
    EXPECT_GE(std::abs(s.mark_m.y()), y.lo);
    EXPECT_LE(std::abs(s.mark_m.y()), y.hi);
    far += !s.reachable;
    floors.insert(s.floor);
    lightings.insert(s.lighting);
    EXPECT_LT(s.light_direction_m.z(), 0.0);  // shines downwards
    EXPECT_NEAR(s.light_direction_m.norm(), 1.0, 1e-9);
    EXPECT_LE(s.distractors.size(), 3u);
    for (const Distractor& d : s.distractors) {
      EXPECT_GE(d.position_m.x(), region.distractor_x_m.lo);
      EXPECT_LE(d.position_m.x(), region.distractor_x_m.hi);
      EXPECT_LE(std::abs(d.position_m.y()), region.distractor_abs_y_m.hi);
      // Not on the mark: its edge (half diagonal 28 mm) and the distractor's keep the clearance.
      EXPECT_GT((d.position_m - s.mark_m).norm(), 0.5 * d.size_m + 0.02 + 0.0282);
      for (const Eigen::Vector2d& foot : kFeet)
        EXPECT_GT((d.position_m - foot).norm(), 0.5 * d.size_m + 0.02);
    }
  }
  // The share out of reach is the one asked for (binomial, 400 draws: sd ~ 2.2 %).
  EXPECT_NEAR(static_cast<double>(far) / n, 0.25, 0.07);
  EXPECT_EQ(floors.size(), variation_floors().size());
  EXPECT_EQ(lightings.size(), variation_lightings().size());
}

TEST(EvalSampling, ShardsPartitionTheRun) {
  const int episodes = 37, shards = 4;
  std::vector<int> owners(episodes, 0);
  for (int s = 0; s < shards; ++s)
    for (int i = 0; i < episodes; ++i) owners[i] += in_shard(i, s, shards);
  for (int i = 0; i < episodes; ++i) EXPECT_EQ(owners[i], 1) << "episode " << i;
}

TEST(EvalVariations, ParsesTheListAndNamesTheValidWords) {
  const WorldVariations v = parse_world_variations("floor,distractors");
  EXPECT_TRUE(v.floor && v.distractors && !v.lighting);
  EXPECT_EQ(v.to_string(), "floor,distractors");
  EXPECT_TRUE(parse_world_variations("all").lighting);
  EXPECT_FALSE(parse_world_variations("none").any());
  try {
    parse_world_variations("floor,lights");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'lights' is not one of floor, lighting"),
              std::string::npos)
        << e.what();
  }
}

TEST(EvalRegion, ShippedFileLoads) {
  Diagnostics d;
  const auto r = load_sampling_region(kSource + "/configs/eval/reach_mark.yaml", d);
  ASSERT_TRUE(r) << d.to_string();
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  EXPECT_DOUBLE_EQ(r->reach_x_m.lo, 0.10);
  EXPECT_DOUBLE_EQ(r->far_abs_y_m.hi, 0.08);
  EXPECT_NEAR(r->mark_yaw_rad.hi, M_PI / 2, 1e-12);
}

TEST(EvalRegion, ErrorsNameFileLineAndKey) {
  const std::string text =
      "schema_version: 1\n"
      "reachable: {x_m: [0.12, 0.10], abs_y_m: [0.03, 0.05]}\n"
      "out_of_reach: {x_m: [0.28, 0.36], abs_y_m: [0.0, 0.08], z_m: 1}\n"
      "distractors: {x_m: [0.05, 0.4], abs_y_m: [0, 0.2], clearance_m: 3}\n"
      "colour: red\n";
  Diagnostics d;
  EXPECT_FALSE(load_sampling_region_text(text, "region.yaml", d));
  const std::string all = d.to_string();
  EXPECT_EQ(d.error_count(), 4u) << all;
  EXPECT_NE(all.find("region.yaml:2"), std::string::npos) << all;
  EXPECT_NE(all.find("reachable.x_m: must be [lo, hi]"), std::string::npos) << all;
  EXPECT_NE(all.find("region.yaml:3"), std::string::npos) << all;
  EXPECT_NE(all.find("z_m"), std::string::npos) << all;
  EXPECT_NE(all.find("distractors.clearance_m: must be a number in [0, 0.5]"), std::string::npos)
      << all;
  EXPECT_NE(all.find("region.yaml:5"), std::string::npos) << all;

  Diagnostics missing;
  EXPECT_FALSE(load_sampling_region_text("schema_version: 1\n", "r.yaml", missing));
  EXPECT_NE(missing.to_string().find("reachable"), std::string::npos) << missing.to_string();
  EXPECT_NE(missing.to_string().find("out_of_reach"), std::string::npos) << missing.to_string();
}

// A synthetic episode record, as pawprint eval writes it.
json record(int index, const std::string& config, bool reachable, const std::string& outcome,
            double error_mm, const std::string& floor, bool fell = false) {
  return {{"index", index},
          {"config", config},
          {"expected", reachable ? "succeeded" : "unreachable"},
          {"outcome", outcome},
          {"paw_to_mark_m", reachable ? json(error_mm / 1e3) : json()},
          {"fell", fell},
          {"clamped_targets", 0},
          {"sim_time_s", 20.0},
          {"wall_time_s", 4.0},
          {"world", {{"floor", floor}, {"lighting", json()}, {"distractors", json::array()}}}};
}

json report_of(const std::vector<json>& episodes, const std::string& shard) {
  json r = {{"configs", {"a.yaml", "b.yaml"}},
            {"seed", 1},
            {"episodes_requested", 4},
            {"shard", shard},
            {"success_mm", 10.0},
            {"unreachable_share", 0.2},
            {"max_time_s", 60.0},
            {"world_variations", "floor"},
            {"region", {{"file", "r.yaml"}}},
            {"episodes", episodes}};
  complete_report(r);
  return r;
}

TEST(EvalReport, MergedShardsGiveTheBreakdownOfTheWholeRun) {
  // Config a: 3 hits (2, 3, 5 mm) and one correct unreachable; config b: a 12 mm miss on wood.
  const std::vector<json> shard0{record(0, "a.yaml", true, "succeeded", 2.0, "grey"),
                                 record(0, "b.yaml", true, "succeeded", 3.0, "grey"),
                                 record(2, "a.yaml", true, "succeeded", 5.0, "wood"),
                                 record(2, "b.yaml", true, "succeeded", 12.0, "wood")};
  const std::vector<json> shard1{record(1, "a.yaml", false, "unreachable", 0, "grey"),
                                 record(1, "b.yaml", false, "unreachable", 0, "grey"),
                                 record(3, "a.yaml", true, "succeeded", 3.0, "wood"),
                                 record(3, "b.yaml", true, "succeeded", 2.0, "wood")};
  const json merged =
      merge_reports({report_of(shard0, "0/2"), report_of(shard1, "1/2")}, {"s0.json", "s1.json"});
  ASSERT_EQ(merged["episodes"].size(), 8u);
  EXPECT_EQ(merged["episodes"][0]["index"], 0);
  EXPECT_EQ(merged["episodes"][1]["config"], "b.yaml");
  EXPECT_EQ(merged["episodes"][7]["index"], 3);

  const json& a = merged["by_config"]["a.yaml"];
  EXPECT_EQ(a["summary"]["reachable_episodes"], 3);
  EXPECT_DOUBLE_EQ(a["summary"]["success_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(a["summary"]["error_mm"]["median"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(a["summary"]["error_mm"]["max"].get<double>(), 5.0);
  EXPECT_EQ(a["summary"]["unreachable_correct"], 1);
  EXPECT_EQ(a["by_floor"]["grey"]["episodes"], 2);
  EXPECT_EQ(a["by_floor"]["wood"]["episodes"], 2);
  EXPECT_DOUBLE_EQ(a["by_floor"]["wood"]["error_mm"]["median"].get<double>(), 4.0);
  EXPECT_EQ(a["by_distractors"]["0"]["episodes"], 4);

  const json& b = merged["by_config"]["b.yaml"];
  EXPECT_NEAR(b["summary"]["success_rate"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(b["by_floor"]["wood"]["success_rate"].get<double>(), 0.5);
  // b misses the success target (and a p95 of 11.1 mm the p95 one); a passes all of its own.
  EXPECT_FALSE(merged["targets_passed"].get<bool>());
  for (const json& t : a["targets"]) EXPECT_NE(t["pass"], false) << t.dump();
  EXPECT_EQ(b["targets"][0]["pass"], false);
  EXPECT_EQ(b["targets"][2]["pass"], false);
  EXPECT_EQ(b["targets"][3]["pass"], true);  // falls

  // The merged report is the same as one run over all episodes.
  std::vector<json> all = shard0;
  all.insert(all.end(), shard1.begin(), shard1.end());
  EXPECT_EQ(report_of(all, "0/1")["by_config"], merged["by_config"]);

  const std::string md = report_markdown(merged);
  EXPECT_NE(md.find("**Targets: FAIL**"), std::string::npos) << md;
  EXPECT_NE(md.find("| wood | 2 | 1/2 |"), std::string::npos) << md;
}

TEST(EvalReport, MergeRefusesOverlapsAndOtherRuns) {
  const json s0 = report_of({record(0, "a.yaml", true, "succeeded", 2.0, "grey")}, "0/2");
  EXPECT_THROW(merge_reports({s0, s0}, {"x.json", "y.json"}), std::invalid_argument);
  // The same region read from another checkout merges; other numbers do not.
  json moved = report_of({record(1, "a.yaml", true, "succeeded", 2.0, "grey")}, "1/2");
  moved["region"]["file"] = "/elsewhere/r.yaml";
  EXPECT_EQ(merge_reports({s0, moved}, {"x.json", "y.json"})["episodes"].size(), 2u);
  moved["region"]["reachable"] = {{"x_m", {0.1, 0.2}}};
  EXPECT_THROW(merge_reports({s0, moved}, {"x.json", "y.json"}), std::invalid_argument);
  json other = report_of({record(1, "a.yaml", true, "succeeded", 2.0, "grey")}, "1/2");
  other["seed"] = 2;
  try {
    merge_reports({s0, other}, {"x.json", "y.json"});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("y.json: 'seed' differs"), std::string::npos) << e.what();
  }
}

TEST(EvalReport, FallsAndClampsFailTheirTargets) {
  std::vector<json> eps{record(0, "a.yaml", true, "succeeded", 2.0, "grey", /*fell=*/true),
                        record(1, "a.yaml", true, "succeeded", 2.0, "grey")};
  eps[1]["clamped_targets"] = 3;
  const json r = report_of(eps, "0/1");
  const json& t = r["by_config"]["a.yaml"]["targets"];
  EXPECT_EQ(t[3]["name"], "falls");
  EXPECT_EQ(t[3]["pass"], false);
  EXPECT_EQ(t[5]["value"], 3);
  EXPECT_EQ(t[5]["pass"], false);
  EXPECT_TRUE(t[4]["pass"].is_null());  // no out-of-reach marks: n/a
  EXPECT_DOUBLE_EQ(r["by_config"]["a.yaml"]["summary"]["success_rate"].get<double>(), 0.5);
}

TEST(EvalVariations, WorldVariantReplacesFloorAndLightingAndAddsDistractors) {
  Diagnostics d;
  const auto base = load_world(kSource + "/configs/worlds/wood_floor.yaml", d);
  ASSERT_TRUE(base) << d.to_string();
  const EpisodeSpec spec = sample_episode(2, 5, SamplingRegion{}, 0.2, kAll, kFeet, 0.04);
  const World w = world_variant(*base, spec);
  const Floor& floor =
      std::find_if(variation_floors().begin(), variation_floors().end(), [&](const auto& f) {
        return f.first == spec.floor;
      })->second;
  EXPECT_EQ(w.floor.kind, floor.kind);
  EXPECT_EQ(w.floor.colour, floor.colour);
  EXPECT_EQ(w.lighting.direction, spec.light_direction_m);
  EXPECT_NEAR(w.lighting.intensity, spec.lighting == "dim" ? 0.35 : 0.9, 1e-12);
  // The world's own orange ball stays; the spec's come after it.
  ASSERT_EQ(w.distractors.size(), base->distractors.size() + spec.distractors.size());
  EXPECT_EQ(w.distractors.front().name, "orange_ball");
  EXPECT_EQ(w.distractors.back().position_m, spec.distractors.back().position_m);
  EXPECT_EQ(w.marks.size(), base->marks.size());
  // No variation: the world as it was.
  const World same =
      world_variant(*base, sample_episode(2, 5, SamplingRegion{}, 0.2, {}, kFeet, 0.04));
  EXPECT_EQ(same.floor.colour, base->floor.colour);
  EXPECT_EQ(same.distractors.size(), base->distractors.size());
}

/// Mean R, G, B over the bottom quarter of an RGB image (the floor in front of the robot).
Eigen::Vector3d bottom_mean(const Image& image) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int v = image.height * 3 / 4; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u, ++n)
      for (int c = 0; c < 3; ++c) sum[c] += image.row(v)[3 * u + c];
  return sum / n;
}

TEST(EvalEpisode, FloorVariationChangesWhatTheHeadSees) {
  const std::string config = kSource + "/configs/reach_mark.yaml";
  EpisodeOptions o;
  o.probe = skills::reach_report();
  o.max_time_s = 0.1;
  o.snapshots = true;
  o.third_width_px = 32;
  o.third_height_px = 24;
  const EpisodeResult plain = run_episode(config, o);

  EpisodeSpec spec;
  spec.floor = "green_carpet";
  std::string base_floor;
  o.world_variant = [&](const Simulator& s) {
    base_floor = s.world().name;
    return world_variant(s.world(), spec);
  };
  const EpisodeResult varied = run_episode(config, o);
  EXPECT_EQ(base_floor, "reach_mark");  // the variant starts from the config's world
  ASSERT_FALSE(plain.snapshots.empty());
  ASSERT_FALSE(varied.snapshots.empty());
  const Eigen::Vector3d grey = bottom_mean(plain.snapshots.back().head);
  const Eigen::Vector3d green = bottom_mean(varied.snapshots.back().head);
  // The config's floor is grey (128, 128, 128 lit): channels within a few levels of each other.
  EXPECT_LT(std::abs(grey[0] - grey[1]), 12.0) << grey.transpose();
  EXPECT_LT(std::abs(grey[1] - grey[2]), 12.0) << grey.transpose();
  // The carpet (40, 110, 45) and (25, 80, 30): green well above red and blue.
  EXPECT_GT(green[1], green[0] + 25.0) << green.transpose();
  EXPECT_GT(green[1], green[2] + 25.0) << green.transpose();
  EXPECT_EQ(varied.clamped_targets, 0u);
}

}  // namespace
}  // namespace pawprint::sim
