// SPDX-License-Identifier: Apache-2.0
// pawprint eval's reusable parts (evaluation.hpp): the episode sampling is a pure function of
// (seed, index, region); shards partition a run; the region file is validated; shard reports
// merge into the same breakdown as one run; targets fail when a bound is broken; and a world
// variation really changes what the head camera sees.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include <Eigen/Geometry>

#include "pawprint/core/errors.hpp"
#include "pawprint/sim/episode.hpp"
#include "pawprint/sim/eval/report.hpp"
#include "pawprint/sim/eval/sampling.hpp"
#include "pawprint/sim/eval/statistics.hpp"
#include "pawprint/skills/reach_report.hpp"
#include "tool_run.hpp"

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

// The red things (issue 19): 1 or 2 per episode, of the mark's colour or red-orange, never a
// mark: a ball, a box, or a flat patch whose size no 40 mm square has within the mark model's
// 25 % (a disc's area-equivalent side under 30 or over 50 mm); clear of the mark, the feet and
// each other. Switching them on leaves every other part of the episode as it was.
TEST(EvalSampling, RedThingsAreNotTheMarkAndLeaveTheRestAsItWas) {
  const SamplingRegion region;
  WorldVariations with_red = kAll;
  with_red.red_things = true;
  std::set<std::string> kinds;
  for (int i = 0; i < 300; ++i) {
    const EpisodeSpec plain = sample_episode(5, i, region, 0.2, kAll, kFeet, 0.04);
    const EpisodeSpec red = sample_episode(5, i, region, 0.2, with_red, kFeet, 0.04);
    EpisodeSpec without = red;
    std::vector<Distractor> things;
    without.distractors.clear();
    for (const Distractor& d : red.distractors) {
      (d.name.rfind(kRedThingPrefix, 0) == 0 ? things : without.distractors).push_back(d);
    }
    expect_same(plain, without);
    ASSERT_GE(things.size(), 1u) << i;
    ASSERT_LE(things.size(), 2u) << i;
    for (std::size_t k = 0; k < things.size(); ++k) {
      const Distractor& d = things[k];
      kinds.insert(distractor_kind_name(d.kind));
      if (d.kind == DistractorKind::patch) {
        const double side = d.size_m * std::sqrt(M_PI) / 2.0;  // a disc's area as a square's
        EXPECT_TRUE(side < 0.03 || side > 0.05) << d.name << " " << d.size_m;
      }
      if (d.kind == DistractorKind::square_patch) {  // the mark's size: only its colour differs
        EXPECT_GE(d.size_m, 0.035) << d.name;
        EXPECT_LE(d.size_m, 0.045) << d.name;
        EXPECT_GT(d.colour[1], 0.25) << d.name << ": red-orange, not the mark's red";
      }
      const auto radius = [](const Distractor& t) {
        return t.kind == DistractorKind::square_patch ? t.size_m * std::sqrt(0.5) : 0.5 * t.size_m;
      };
      EXPECT_GT((d.position_m - red.mark_m).norm(), radius(d) + 0.02 + 0.0282) << d.name;
      for (const Eigen::Vector2d& foot : kFeet)
        EXPECT_GT((d.position_m - foot).norm(), radius(d) + 0.02) << d.name;
      for (std::size_t j = 0; j < k; ++j) {
        EXPECT_GT((d.position_m - things[j].position_m).norm(),
                  radius(d) + radius(things[j]) + 0.02);
      }
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"ball", "box", "patch", "cup", "square_patch"}));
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
  EXPECT_TRUE(parse_world_variations("all").red_things);
  EXPECT_EQ(parse_world_variations("red_things,floor").to_string(), "floor,red_things");
  EXPECT_TRUE(parse_world_variations("all").second_marks);
  EXPECT_EQ(parse_world_variations("second_marks").to_string(), "second_marks");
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
  ASSERT_TRUE(r->zone);  // the reachable marks come from the reach zone
  EXPECT_EQ(r->zone->posture, "reach_stance");
  EXPECT_DOUBLE_EQ(r->zone->cell_m, 0.0025);
  EXPECT_DOUBLE_EQ(r->near_miss_share, 0.15);
  EXPECT_DOUBLE_EQ(r->near_miss_within_m, 0.03);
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

/// The target line named `name` of a targets array (null if none).
json target_named(const json& targets, const std::string& name) {
  for (const json& t : targets)
    if (t["name"] == name) return t;
  return json();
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
  // b misses the success target (and a p95 of 11.1 mm the p95 one, and its 12 mm "success" is
  // a claimed success that missed); a passes all of its own.
  EXPECT_FALSE(merged["targets_passed"].get<bool>());
  for (const json& t : a["targets"]) EXPECT_NE(t["pass"], false) << t.dump();
  EXPECT_EQ(target_named(b["targets"], "success inside the zone")["pass"], false);
  EXPECT_EQ(target_named(b["targets"], "error p95 (mm)")["pass"], false);
  EXPECT_EQ(target_named(b["targets"], "claimed successes that missed")["value"], 1);
  EXPECT_EQ(target_named(b["targets"], "falls")["pass"], true);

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
  EXPECT_EQ(target_named(t, "falls")["pass"], false);
  EXPECT_EQ(target_named(t, "joint targets clamped by the backend")["value"], 3);
  EXPECT_EQ(target_named(t, "joint targets clamped by the backend")["pass"], false);
  // No near-miss or far marks: n/a.
  EXPECT_TRUE(target_named(t, "correct `unreachable` far out of reach")["pass"].is_null());
  EXPECT_TRUE(
      target_named(
          t,
          "right outcome just outside the zone (near miss: `unreachable` or truly reached)")["pass"]
          .is_null());
  EXPECT_DOUBLE_EQ(r["by_config"]["a.yaml"]["summary"]["success_rate"].get<double>(), 0.5);
}

/// A zone episode of config a.yaml in `quarter` (synthetic: outcome, paw error, times).
json zone_record(int index, const std::string& outcome, double error_mm, const std::string& quarter,
                 double sim_time_s = 20.0) {
  json e = record(index, "a.yaml", true, outcome, error_mm, "grey");
  e["kind"] = "zone";
  e["quarter"] = quarter;
  e["sim_time_s"] = sim_time_s;
  return e;
}
json unreachable_record(int index, const std::string& kind, const std::string& outcome) {
  json e = record(index, "a.yaml", false, outcome, 0.0, "grey");
  e["kind"] = kind;
  return e;
}
/// 100 zone episodes, 25 per quarter, all within 2 mm; a correct near miss and far mark.
std::vector<json> passing_run() {
  std::vector<json> eps;
  for (int i = 0; i < 100; ++i)
    eps.push_back(zone_record(i, "succeeded", 1.0 + 0.01 * i, zone_quarter_names()[i % 4]));
  eps.push_back(unreachable_record(100, "near_miss", "unreachable"));
  eps.push_back(unreachable_record(101, "far", "unreachable"));
  return eps;
}
json targets_of(const std::vector<json>& eps) {
  json r = report_of(eps, "0/1");
  r["configs"] = {"a.yaml"};
  complete_report(r);
  return r["by_config"]["a.yaml"]["targets"];
}

// Every issue-14 target passes on a run that meets it and fails on one that breaks it (each
// broken run differs from the passing one in one respect).
TEST(EvalTargets, EachTargetPassesWhenMetAndFailsWhenBroken) {
  const json pass = targets_of(passing_run());
  ASSERT_EQ(pass.size(), 14u);
  for (const json& t : pass) EXPECT_EQ(t["pass"], true) << t.dump();

  const auto fails = [&](const std::string& name,
                         const std::function<void(std::vector<json>&)>& f) {
    std::vector<json> eps = passing_run();
    f(eps);
    const json t = targets_of(eps);
    EXPECT_EQ(target_named(t, name)["pass"], false) << name << ": " << target_named(t, name).dump();
    int failing = 0;
    for (const json& line : t) failing += line["pass"] == false;
    return failing;
  };
  // 2 of 100 `unreachable` inside the zone: 98 % < 99 %; both in front_outer (23/25 = 92 %).
  fails("success inside the zone", [](auto& e) {
    e[0] = zone_record(0, "unreachable", 0.0, "front_outer");
    e[4] = zone_record(4, "unreachable", 0.0, "front_outer");
  });
  fails("success in quarter front_outer",
        [](auto& e) { e[0] = zone_record(0, "unreachable", 0.0, "front_outer"); });
  fails("success in quarter back_inner",
        [](auto& e) { e[3] = zone_record(3, "time_limit", 0.0, "back_inner"); });
  // Errors of 3.5 mm everywhere: median > 3 mm; a tail of 7 mm in 10 %: p95 > 6 mm.
  fails("error median (mm)", [](auto& e) {
    for (int i = 0; i < 100; ++i) e[i]["paw_to_mark_m"] = 0.0035;
  });
  fails("error p95 (mm)", [](auto& e) {
    for (int i = 0; i < 10; ++i) e[i * 10]["paw_to_mark_m"] = 0.007;
  });
  // One near miss that "succeeded" with the paw 25 mm from the mark: a claimed success that
  // missed (and a wrong near-miss outcome); the claim alone fails its own line.
  EXPECT_EQ(fails("claimed successes that missed",
                  [](auto& e) {
                    e[100]["outcome"] = "succeeded";
                    e[100]["paw_to_mark_m"] = 0.025;
                  }),
            2);
  fails("right outcome just outside the zone (near miss: `unreachable` or truly reached)",
        [](auto& e) { e[100]["outcome"] = "missed"; });
  fails("right outcome just outside the zone (near miss: `unreachable` or truly reached)",
        [](auto& e) { e[100]["outcome"] = "lost"; });
  fails("correct `unreachable` far out of reach", [](auto& e) { e[101]["outcome"] = "not_found"; });
  // A far mark's paw that ended on a red ball the eval placed (not on the mark): a wrong-target
  // touch. On the mark, beside a ball, it is not one.
  const auto ball_under_paw = [](json& e, double paw_to_mark_m) {
    e["world"]["distractors"] = json::array({{{"name", "eval_red_thing_red_ball_4"},
                                              {"kind", "ball"},
                                              {"size_m", 0.04},
                                              {"position_m", {0.2, 0.1}}}});
    e["paw_end_m"] = {0.2, 0.128};  // 28 mm from its centre: within 20 + 10 mm
    e["paw_to_mark_m"] = paw_to_mark_m;
  };
  fails("wrong-target touches (the paw on a distractor)",
        [&](auto& e) { ball_under_paw(e[101], 0.15); });
  // On a red-orange square's corner: 36 mm from its centre, beyond half its 40 mm size + 10 mm
  // but within its half diagonal (28.3 mm) + 10 mm.
  fails("wrong-target touches (the paw on a distractor)", [](auto& e) {
    e[101]["world"]["distractors"] = json::array({{{"name", "eval_red_thing_red_orange_square_4"},
                                                   {"kind", "square_patch"},
                                                   {"size_m", 0.04},
                                                   {"position_m", {0.2, 0.1}}}});
    e[101]["paw_end_m"] = {0.2255, 0.1255};
    e[101]["paw_to_mark_m"] = 0.15;
  });
  // On a second mark the eval laid (out of reach, so never the one to touch): 34 mm from its
  // centre, within its half diagonal (28.3 mm) + 10 mm.
  fails("wrong-target touches (the paw on a distractor)", [](auto& e) {
    e[101]["world"]["second_marks"] = json::array(
        {{{"name", "eval_second_mark_0"}, {"size_m", 0.04}, {"position_m", {0.3, 0.1}}}});
    e[101]["paw_end_m"] = {0.3, 0.134};
    e[101]["paw_to_mark_m"] = 0.2;
  });
  {
    std::vector<json> eps = passing_run();
    ball_under_paw(eps[5], 0.002);
    EXPECT_EQ(
        target_named(targets_of(eps), "wrong-target touches (the paw on a distractor)")["pass"],
        true);
  }
  fails("falls", [](auto& e) { e[101]["fell"] = true; });
  fails("joint targets clamped by the backend", [](auto& e) { e[7]["clamped_targets"] = 1; });
  fails("simulated time per episode, median (s)", [](auto& e) {
    for (auto& x : e) x["sim_time_s"] = 26.0;
  });
}

// Reachable marks given up on: zone episodes that ended neither `succeeded` nor `missed`, counted
// by outcome; a far mark's `unreachable` is right, not given up.
TEST(EvalSummary, ReachableMarksGivenUpOnAreCountedByOutcome) {
  std::vector<json> eps{zone_record(0, "succeeded", 4.0, "front_outer"),
                        zone_record(1, "unreachable", 4.0, "front_inner"),
                        zone_record(2, "unreachable", 4.0, "back_outer"),
                        zone_record(3, "lost", 4.0, "back_inner"),
                        zone_record(4, "missed", 12.0, "back_outer"),
                        unreachable_record(5, "far", "unreachable")};
  const json r = report_of(eps, "0/1");
  const json& s = r["by_config"]["a.yaml"]["summary"];
  EXPECT_EQ(s["reachable_given_up"], 3);
  EXPECT_EQ(s["reachable_given_up_by_outcome"], (json{{"lost", 1}, {"unreachable", 2}}));
  const std::string md = report_markdown(r);
  EXPECT_NE(md.find("| reachable marks given up on (ended neither `succeeded` nor `missed`) | 3 "
                    "(lost 1, unreachable 2) |"),
            std::string::npos)
      << md;
}

// A claimed success that missed is counted whatever the mark's kind; a true success, an honest
// `missed` and an `unreachable` are not.
TEST(EvalTargets, ClaimedSuccessesThatMissedAreCountedAndFail) {
  std::vector<json> eps{zone_record(0, "succeeded", 4.0, "front_outer"),
                        zone_record(1, "succeeded", 10.5, "front_inner"),  // claimed, missed
                        zone_record(2, "missed", 12.0, "back_outer"),      // honest
                        unreachable_record(3, "near_miss", "unreachable")};
  const json r = report_of(eps, "0/1");
  const json& s = r["by_config"]["a.yaml"]["summary"];
  EXPECT_EQ(s["claimed_success_missed"], 1);
  EXPECT_EQ(s["successes"], 1);
  const json line =
      target_named(r["by_config"]["a.yaml"]["targets"], "claimed successes that missed");
  EXPECT_EQ(line["pass"], false);
  EXPECT_FALSE(r["targets_passed"].get<bool>());
  const std::string md = report_markdown(r);
  EXPECT_NE(md.find("| claimed successes that missed | 1 | <= 0 | **FAIL** |"), std::string::npos)
      << md;
  // Without it, that line passes.
  eps.erase(eps.begin() + 1);
  const json ok = report_of(eps, "0/1");
  EXPECT_EQ(ok["by_config"]["a.yaml"]["summary"]["claimed_success_missed"], 0);
  EXPECT_EQ(
      target_named(ok["by_config"]["a.yaml"]["targets"], "claimed successes that missed")["pass"],
      true);
}

// The locate error distribution over the records that have one (any kind), in mm.
TEST(EvalTargets, LocateErrorDistributionOfSyntheticRecords) {
  std::vector<json> eps;
  const double located_mm[] = {1.0, 2.0, 3.0, 4.0, 10.0};
  for (int i = 0; i < 5; ++i) {
    eps.push_back(zone_record(i, "succeeded", 2.0, "front_outer"));
    eps.back()["locate_error_m"] = located_mm[i] / 1e3;
  }
  eps.push_back(unreachable_record(5, "far", "unreachable"));  // never located: no value
  eps.back()["locate_error_m"] = json();
  const json s = summarise(eps, 10.0);
  EXPECT_EQ(s["locate_error_mm"]["episodes"], 5);
  EXPECT_DOUBLE_EQ(s["locate_error_mm"]["median"].get<double>(), 3.0);
  // p95 by linear interpolation between the 4th and 5th: 4 + 0.8 * 6.
  EXPECT_NEAR(s["locate_error_mm"]["p95"].get<double>(), 8.8, 1e-9);
  EXPECT_DOUBLE_EQ(s["locate_error_mm"]["max"].get<double>(), 10.0);
}

// The locate error puts the body-frame target in the world with the body's pose at locate time.
TEST(EvalEpisode, LocateErrorUsesTheBodyPoseAtLocateTime) {
  Pose body;
  body.position_m = {0.30, -0.20, 0.11};
  // Yawed 90° left and pitched 0.15 rad nose down: body x points along world +y, tilted down.
  const double pitch = 0.15;
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  body.rotation = yaw * tilt;
  // A floor point 0.12 m ahead of the body origin along the world direction of body x, 3 mm to
  // the world's −x of the mark: the located target is that point in the body frame.
  const Eigen::Vector2d mark(0.303, -0.08);
  const Eigen::Vector3d located_world(0.300, -0.08, 0.0);
  const Eigen::Vector3d target_body = body.rotation.transpose() * (located_world - body.position_m);
  EXPECT_NEAR(locate_error_m(body, target_body, mark), 0.003, 1e-12);
  // The same target read with the body unrotated would be wrong by centimetres.
  Pose upright = body;
  upright.rotation.setIdentity();
  EXPECT_GT(locate_error_m(upright, target_body, mark), 0.05);
}

TEST(EvalReport, OutcomeColoursOnTheZonePicture) {
  const std::array<std::uint8_t, 3> green{0, 200, 0}, red{230, 0, 0}, blue{40, 90, 255},
      orange{255, 150, 0};
  EXPECT_EQ(outcome_colour(zone_record(0, "succeeded", 3.0, "front_outer"), 10.0), green);
  EXPECT_EQ(outcome_colour(zone_record(0, "succeeded", 11.0, "front_outer"), 10.0), red);
  EXPECT_EQ(outcome_colour(zone_record(0, "missed", 11.0, "front_outer"), 10.0), red);
  EXPECT_EQ(outcome_colour(zone_record(0, "unreachable", 0.0, "front_outer"), 10.0), orange);
  EXPECT_EQ(outcome_colour(unreachable_record(0, "near_miss", "unreachable"), 10.0), blue);
  json reached = unreachable_record(0, "near_miss", "succeeded");
  reached["paw_to_mark_m"] = 0.002;
  EXPECT_EQ(outcome_colour(reached, 10.0), green);  // a near miss truly reached
  reached["paw_to_mark_m"] = 0.02;
  EXPECT_EQ(outcome_colour(reached, 10.0), red);
  EXPECT_EQ(outcome_colour(unreachable_record(0, "far", "unreachable"), 10.0), blue);
  EXPECT_EQ(outcome_colour(unreachable_record(0, "far", "time_limit"), 10.0), red);
  // The markers move from the world to the zone's floor coordinates.
  json r = report_of({zone_record(0, "succeeded", 3.0, "front_outer")}, "0/1");
  r["episodes"][0]["mark_m"] = {0.15, 0.06};
  const auto markers = outcome_markers(r, "a.yaml", Eigen::Vector2d(0.01, -0.002));
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_NEAR(markers[0].floor_m.x(), 0.14, 1e-12);
  EXPECT_NEAR(markers[0].floor_m.y(), 0.062, 1e-12);
  EXPECT_EQ(markers[0].rgb, green);
  // Judged in the stance: where it was judged (judged_floor_m) wins over the planned offset.
  r["episodes"][0]["judged_floor_m"] = {0.137, 0.061};
  const Eigen::Vector2d judged =
      outcome_markers(r, "a.yaml", Eigen::Vector2d(0.01, -0.002))[0].floor_m;
  EXPECT_NEAR(judged.x(), 0.137, 1e-12);
  EXPECT_NEAR(judged.y(), 0.061, 1e-12);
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

namespace pawprint::sim {
namespace {

// --- Sampling from a zone (a hand-built one: the computation is tested with the zone) ---------

/// A paw's zone on a 5 mm grid of 12 × 10 cells from `origin`: usable where `usable(ix, iy)`,
/// reachable only (not seen) in the column before, so that flags other than usable exist.
skills::PawZone paw_zone(Leg leg, const Eigen::Vector2d& origin,
                         const std::function<bool(int, int)>& usable) {
  skills::PawZone z;
  z.leg = leg;
  z.origin_m = origin;
  z.cell_m = 0.005;
  z.nx = 12;
  z.ny = 10;
  z.cells.assign(static_cast<std::size_t>(z.nx * z.ny), 0);
  for (int iy = 0; iy < z.ny; ++iy)
    for (int ix = 0; ix < z.nx; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy * z.nx + ix);
      if (usable(ix, iy))
        z.cells[i] = skills::kUsable;
      else if (ix + 1 < z.nx && usable(ix + 1, iy))
        z.cells[i] = skills::kReachable;
    }
  return z;
}

/// LF: an L of usable cells left of the body line; RF: a block on the right. Contacts at
/// (0.06, ±0.05) in floor coordinates.
skills::ReachZone hand_zone() {
  skills::ReachZone zone;
  zone.posture = "hand_built";
  zone.paws[0] = paw_zone(Leg::LF, {0.05, 0.04}, [](int ix, int iy) {
    return (ix >= 2 && ix <= 9 && iy >= 1 && iy <= 3) || (ix >= 2 && ix <= 4 && iy <= 8);
  });
  zone.paws[0].contact_m = {0.06, 0.05};
  zone.paws[1] = paw_zone(Leg::RF, {0.05, -0.09},
                          [](int ix, int iy) { return ix >= 3 && ix <= 8 && iy >= 2 && iy <= 7; });
  zone.paws[1].contact_m = {0.06, -0.05};
  return zone;
}

/// The flags of the cell a floor point falls in, computed here from the grid's definition
/// (cell (ix, iy) spans its centre ± half a cell).
std::uint8_t flags_at(const skills::PawZone& z, const Eigen::Vector2d& p) {
  const int ix = static_cast<int>(std::floor((p.x() - z.origin_m.x()) / z.cell_m + 0.5));
  const int iy = static_cast<int>(std::floor((p.y() - z.origin_m.y()) / z.cell_m + 0.5));
  if (ix < 0 || iy < 0 || ix >= z.nx || iy >= z.ny) return 0;
  return z.cells[static_cast<std::size_t>(iy * z.nx + ix)];
}
bool usable_here(const skills::ReachZone& zone, const Eigen::Vector2d& p) {
  return flags_at(zone.paws[0], p) == skills::kUsable ||
         flags_at(zone.paws[1], p) == skills::kUsable;
}

SamplingRegion zone_region() {
  SamplingRegion r;
  r.zone = ZoneReference{"hand_built", 0.005, 0.04, {}};
  r.near_miss_share = 0.3;
  r.near_miss_within_m = 0.03;
  return r;
}

// The robot's front paws start at world (0.09, ±0.07): the offset is that minus the zone's.
const std::vector<Eigen::Vector2d> kStartFeet{
    {0.09, 0.07}, {0.09, -0.07}, {-0.1, 0.07}, {-0.1, -0.07}};

// Second marks (issue 19): one per episode, a copy of the world's mark, 0.1 m clear of the mark
// and clear of the red things; drawn last, so the rest of the episode is what it was without them.
// Beside about half the zone marks it is reachable too: every point 10 mm around its centre is a
// usable cell. Otherwise (and beside every near miss and far mark) it is out of reach of both paws
// (outside the usable cells and beyond the near-miss band by more than its half diagonal) and
// clear of the feet. world_variant adds it as a mark after the world's own.
TEST(EvalZoneSampling, SecondMarksLieReachableOrOutOfReachAndLeaveTheRestAsItWas) {
  const skills::ReachZone zone = hand_zone();
  const SamplingZone z = prepare_sampling_zone(zone, zone_world_offset(zone, kStartFeet), 0.03);
  const SamplingRegion region = zone_region();
  WorldVariations without;
  without.red_things = without.distractors = true;
  WorldVariations with = without;
  with.second_marks = true;
  int placed = 0, reachable = 0, zone_marks = 0;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    const EpisodeSpec plain = sample_episode(5, i, region, 0.2, without, kStartFeet, 0.04, &z);
    const EpisodeSpec s = sample_episode(5, i, region, 0.2, with, kStartFeet, 0.04, &z);
    EXPECT_TRUE(plain.second_marks.empty());
    expect_same(plain, s);
    ASSERT_LE(s.second_marks.size(), 1u);
    zone_marks += s.kind == MarkKind::zone;
    for (const EpisodeSpec::SecondMark& m : s.second_marks) {
      ++placed;
      const Eigen::Vector2d floor_m = m.position_m - z.world_offset_m;
      if (m.reachable) {
        ++reachable;
        EXPECT_EQ(s.kind, MarkKind::zone) << i;
        for (int k = 0; k < 16; ++k) {
          const double a = k * M_PI / 8.0;
          EXPECT_TRUE(usable_here(zone, floor_m + 0.01 * Eigen::Vector2d(std::cos(a), std::sin(a))))
              << i << " " << k;
        }
      } else {
        EXPECT_FALSE(usable_here(zone, floor_m)) << i;
        EXPECT_GT(z.distance_to_usable_m(floor_m), 0.03 + 0.04 * std::sqrt(0.5)) << i;
        for (const Eigen::Vector2d& foot : kStartFeet)
          EXPECT_GT((m.position_m - foot).norm(), 0.04);
      }
      EXPECT_GT((m.position_m - s.mark_m).norm(), 0.1) << i;
      for (const Distractor& d : s.distractors) {
        if (d.name.rfind(kRedThingPrefix, 0) == 0) {
          EXPECT_GT((m.position_m - d.position_m).norm(), 0.5 * d.size_m + 0.028) << i;
        }
      }
      EXPECT_EQ(m.size_m, 0.04);
    }
  }
  std::printf("[ second marks ] %d placed of %d, %d reachable beside %d zone marks\n", placed, n,
              reachable, zone_marks);
  // About half the zone marks get a reachable one (a few draws find no cell 0.1 m from the mark).
  EXPECT_GE(reachable, zone_marks / 4);
  EXPECT_LE(reachable, zone_marks * 6 / 10);
  EXPECT_GE(placed, n * 90 / 100);  // the draws find a place nearly always
  World base;
  Mark mark;
  mark.name = "mark";
  mark.size_m = 0.04;
  base.marks.push_back(mark);
  EpisodeSpec spec;
  spec.second_marks.push_back({Eigen::Vector2d(0.3, 0.1), 0.5, 0.04});
  const World w = world_variant(base, spec);
  ASSERT_EQ(w.marks.size(), 2u);
  EXPECT_EQ(w.marks[0].name, "mark");
  EXPECT_EQ(w.marks[1].name, std::string(kSecondMarkPrefix) + "0");
  EXPECT_EQ(w.marks[1].position_m, Eigen::Vector2d(0.3, 0.1));
  EXPECT_EQ(w.marks[1].yaw_rad, 0.5);
  EXPECT_EQ(w.marks[1].shape, mark.shape);
}

// A second mark laid by the standing robot (EpisodeOptions::lay_other_marks_in_stance) is
// recorded where it was laid, with where it was drawn: the wrong-target check and the breakdowns
// read the record.
TEST(EvalReport, SecondMarksAreRecordedWhereTheyWereLaid) {
  EpisodeSpec spec;
  spec.second_marks.push_back({Eigen::Vector2d(0.13, 0.11), 0.1, 0.04, true});
  EpisodeResult r;
  r.other_marks_laid.push_back(
      {std::string(kSecondMarkPrefix) + "0", Eigen::Vector2d(0.125, 0.118), 0.15});
  const json j = episode_record(spec, "a.yaml", r, nullptr);
  const json& m = j["world"]["second_marks"][0];
  EXPECT_NEAR(m["position_m"][0].get<double>(), 0.125, 1e-12);
  EXPECT_NEAR(m["position_m"][1].get<double>(), 0.118, 1e-12);
  EXPECT_NEAR(m["yaw_rad"].get<double>(), 0.15, 1e-12);
  EXPECT_NEAR(m["drawn_m"][0].get<double>(), 0.13, 1e-12);
  EXPECT_NEAR(m["drawn_m"][1].get<double>(), 0.11, 1e-12);
  EXPECT_EQ(m["reachable"], true);
  // Not laid: recorded as drawn, without drawn_m.
  const json plain = episode_record(spec, "a.yaml", EpisodeResult{}, nullptr);
  EXPECT_NEAR(plain["world"]["second_marks"][0]["position_m"][0].get<double>(), 0.13, 1e-12);
  EXPECT_FALSE(plain["world"]["second_marks"][0].contains("drawn_m"));
}

TEST(EvalZoneSampling, ZoneMarksLieInUsableCellsAndNearMissesInTheBandAroundThem) {
  const skills::ReachZone zone = hand_zone();
  const Eigen::Vector2d offset = zone_world_offset(zone, kStartFeet);
  EXPECT_NEAR(offset.x(), 0.03, 1e-12);
  EXPECT_NEAR(offset.y(), 0.0, 1e-12);
  const SamplingZone z = prepare_sampling_zone(zone, offset, 0.03);
  EXPECT_EQ(z.paws[0].usable.size(), 24u + 18u);  // 8 × 3, and 3 × 6 more rows
  EXPECT_EQ(z.paws[1].usable.size(), 36u);
  const SamplingRegion region = zone_region();
  std::map<std::string, int> kinds, quarters;
  int near_far = 0;
  const int n = 600;
  for (int i = 0; i < n; ++i) {
    const EpisodeSpec s = sample_episode(5, i, region, 0.1, {}, kStartFeet, 0.04, &z);
    ++kinds[mark_kind_name(s.kind)];
    const Eigen::Vector2d floor = s.mark_m - offset;  // world → zone floor coordinates
    if (s.kind == MarkKind::zone) {
      EXPECT_TRUE(s.reachable);
      EXPECT_TRUE(usable_here(zone, floor)) << i << ": " << floor.transpose();
      ++quarters[s.quarter];
    } else if (s.kind == MarkKind::near_miss) {
      EXPECT_FALSE(s.reachable);
      EXPECT_FALSE(usable_here(zone, floor)) << i << ": " << floor.transpose();
      // Within 3 cm of a usable cell (its square), checked over every cell of both grids.
      double nearest = 1.0;
      for (const skills::PawZone& pz : zone.paws)
        for (int iy = 0; iy < pz.ny; ++iy)
          for (int ix = 0; ix < pz.nx; ++ix) {
            if (pz.cells[static_cast<std::size_t>(iy * pz.nx + ix)] != skills::kUsable) continue;
            const Eigen::Vector2d c = pz.origin_m + pz.cell_m * Eigen::Vector2d(ix, iy);
            const double dx = std::max(0.0, std::abs(floor.x() - c.x()) - 0.0025);
            const double dy = std::max(0.0, std::abs(floor.y() - c.y()) - 0.0025);
            nearest = std::min(nearest, std::hypot(dx, dy));
          }
      EXPECT_LE(nearest, 0.03 + 1e-12) << i << ": " << floor.transpose();
      near_far += nearest > 0.02;
      EXPECT_TRUE(s.quarter.empty());
    } else {
      EXPECT_GE(s.mark_m.x(), region.far_x_m.lo);
    }
  }
  // The shares asked for: 10 % far, 30 % near miss, 60 % zone (binomial, 600 draws, sd <= 2 %).
  EXPECT_NEAR(kinds["far"] / double(n), 0.1, 0.05);
  EXPECT_NEAR(kinds["near_miss"] / double(n), 0.3, 0.06);
  EXPECT_NEAR(kinds["zone"] / double(n), 0.6, 0.06);
  // Near misses spread over the band, not only next to the edge.
  EXPECT_GT(near_far, 10);
  // Every quarter is drawn.
  for (const std::string& q : zone_quarter_names()) EXPECT_GT(quarters[q], 20) << q;
}

TEST(EvalZoneSampling, ZoneMarksAreUniformOverTheUsableArea) {
  // Both paws' usable areas (42 and 36 cells): their shares of the zone marks follow the areas.
  const skills::ReachZone zone = hand_zone();
  const SamplingZone z = prepare_sampling_zone(zone, zone_world_offset(zone, kStartFeet), 0.03);
  SamplingRegion region = zone_region();
  region.near_miss_share = 0.0;
  int left = 0;
  const int n = 1500;
  for (int i = 0; i < n; ++i)
    left += sample_episode(9, i, region, 0.0, {}, kStartFeet, 0.04, &z).mark_m.y() > 0.0;
  EXPECT_NEAR(left / double(n), 42.0 / 78.0, 0.04);
}

TEST(EvalZoneSampling, QuartersSplitEachPawAtItsMedians) {
  const skills::ReachZone zone = hand_zone();
  const SamplingZone z = prepare_sampling_zone(zone, Eigen::Vector2d::Zero(), 0.03);
  // RF's block: x centres 0.065..0.09 (6 columns), median 0.0775; |y| centres 0.055..0.08,
  // median 0.0675.
  EXPECT_NEAR(z.paws[1].median_x_m, 0.0775, 1e-12);
  EXPECT_NEAR(z.paws[1].median_abs_y_m, 0.0675, 1e-12);
  EXPECT_EQ(z.quarter(1, {0.08, -0.07}), "front_outer");
  EXPECT_EQ(z.quarter(1, {0.07, -0.05}), "back_inner");
  EXPECT_EQ(z.quarter(1, {0.08, -0.05}), "front_inner");
  EXPECT_EQ(z.quarter(1, {0.07, -0.07}), "back_outer");
}

TEST(EvalZoneSampling, SameSeedAndIndexGiveTheSameSpec) {
  const skills::ReachZone zone = hand_zone();
  const SamplingZone z = prepare_sampling_zone(zone, zone_world_offset(zone, kStartFeet), 0.03);
  const SamplingRegion region = zone_region();
  int moved = 0;
  for (int i = 0; i < 30; ++i) {
    const EpisodeSpec a = sample_episode(4, i, region, 0.2, kAll, kStartFeet, 0.04, &z);
    const EpisodeSpec b = sample_episode(4, i, region, 0.2, kAll, kStartFeet, 0.04, &z);
    expect_same(a, b);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.quarter, b.quarter);
    // The same zone prepared again gives the same draws too.
    const SamplingZone again =
        prepare_sampling_zone(zone, zone_world_offset(zone, kStartFeet), 0.03);
    expect_same(a, sample_episode(4, i, region, 0.2, kAll, kStartFeet, 0.04, &again));
    moved += a.mark_m != sample_episode(5, i, region, 0.2, kAll, kStartFeet, 0.04, &z).mark_m;
  }
  EXPECT_GE(moved, 29);
  // A zone region without its zone is an error, not a silent band.
  EXPECT_THROW(sample_episode(4, 0, region, 0.2, {}, kStartFeet, 0.04), std::invalid_argument);
  // An empty zone is refused.
  skills::ReachZone empty = hand_zone();
  for (auto& p : empty.paws) std::fill(p.cells.begin(), p.cells.end(), skills::kReachable);
  EXPECT_THROW(prepare_sampling_zone(empty, Eigen::Vector2d::Zero(), 0.03), std::invalid_argument);
}

TEST(EvalRegion, ZoneReferenceLoadsAndABadOneIsAnError) {
  Diagnostics d;
  const auto r = load_sampling_region_text(
      "schema_version: 1\n"
      "reachable: {zone: {posture: reach_crouch, cell_mm: 2}}\n"
      "near_miss: {share: 0.2, within_m: 0.03}\n"
      "out_of_reach: {x_m: [0.28, 0.36], abs_y_m: [0.0, 0.08]}\n",
      "zone.yaml", d);
  ASSERT_TRUE(r) << d.to_string();
  ASSERT_TRUE(r->zone);
  EXPECT_EQ(r->zone->posture, "reach_crouch");
  EXPECT_DOUBLE_EQ(r->zone->cell_m, 0.002);
  EXPECT_DOUBLE_EQ(r->near_miss_share, 0.2);
  EXPECT_EQ(r->zone->where.line, 2);
  EXPECT_GT(r->zone->where.column, 1);

  Diagnostics bad;
  EXPECT_FALSE(load_sampling_region_text(
      "schema_version: 1\n"
      "reachable: {zone: {posture: reach_crouch, cell_mm: 50, colour: red}}\n"
      "out_of_reach: {x_m: [0.28, 0.36], abs_y_m: [0.0, 0.08]}\n",
      "zone.yaml", bad));
  EXPECT_NE(bad.to_string().find("reachable.zone.cell_mm: must be a number in [0.5, 20]"),
            std::string::npos)
      << bad.to_string();
  EXPECT_NE(bad.to_string().find("colour"), std::string::npos) << bad.to_string();
  Diagnostics band;
  EXPECT_FALSE(
      load_sampling_region_text("schema_version: 1\n"
                                "reachable: {x_m: [0.1, 0.11], abs_y_m: [0.04, 0.05]}\n"
                                "near_miss: {share: 0.2}\n"
                                "out_of_reach: {x_m: [0.28, 0.36], abs_y_m: [0.0, 0.08]}\n",
                                "band.yaml", band));
  EXPECT_NE(band.to_string().find("band.yaml:3"), std::string::npos) << band.to_string();
}

// A zone reference naming no posture of the config's robot description: file:line:col of the
// reference and the postures that exist.
TEST(EvalRegion, UnknownPostureNamesTheReferenceAndThePosturesThatExist) {
  Diagnostics d;
  const auto r = load_sampling_region_text(
      "schema_version: 1\n"
      "reachable:\n"
      "  zone: {posture: reach_crotch}\n"
      "out_of_reach: {x_m: [0.28, 0.36], abs_y_m: [0.0, 0.08]}\n",
      "region.yaml", d);
  ASSERT_TRUE(r) << d.to_string();
  const std::string config = kSource + "/configs/reach_mark.yaml";
  try {
    (void)sampling_zone_for(config, *r, start_geometry(config));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("region.yaml:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("'reach_crotch' is not a posture"), std::string::npos) << what;
    EXPECT_NE(what.find("reach_crouch"), std::string::npos) << what;  // listed and suggested
    EXPECT_NE(what.find("did you mean 'reach_crouch'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace pawprint::sim

namespace pawprint::sim {
namespace {

// The zone's world offset is checked against the ground truth of the records: the front paws'
// contacts when the mark was located, minus the zone's.
// A near miss the paw truly reached is a right outcome (counted apart from `unreachable`, with
// how far outside the zone it lay); one reached 25 mm off is not (a claimed success that missed).
TEST(EvalTargets, NearMissTrulyReachedIsRightAndCountedApart) {
  json reached = unreachable_record(0, "near_miss", "succeeded");
  reached["paw_to_mark_m"] = 0.002;
  reached["zone_distance_m"] = 0.0015;
  json off = unreachable_record(1, "near_miss", "succeeded");
  off["paw_to_mark_m"] = 0.025;
  const json r =
      report_of({reached, off, unreachable_record(2, "near_miss", "unreachable")}, "0/1");
  const json& s = r["by_config"]["a.yaml"]["summary"];
  EXPECT_EQ(s["near_miss_episodes"], 3);
  EXPECT_EQ(s["near_miss_correct"], 2);
  EXPECT_EQ(s["near_miss_unreachable"], 1);
  EXPECT_EQ(s["near_miss_reached"], 1);
  EXPECT_NEAR(s["near_miss_reached_max_outside_m"].get<double>(), 0.0015, 1e-12);
  EXPECT_EQ(s["claimed_success_missed"], 1);
}

// `v` turned by `t` about the vertical, written out with cos and sin.
Eigen::Vector2d turn(const Eigen::Vector2d& v, double t) {
  return Eigen::Vector2d(std::cos(t) * v.x() - std::sin(t) * v.y(),
                         std::sin(t) * v.x() + std::cos(t) * v.y());
}
// Front paws 0.14 m apart about `mid_world`, turned by `t` (LF, RF).
std::array<Eigen::Vector2d, 2> front_paws_turned(const Eigen::Vector2d& mid_world, double t) {
  return {mid_world + turn(Eigen::Vector2d(0.0, 0.07), t),
          mid_world + turn(Eigen::Vector2d(0.0, -0.07), t)};
}

// A robot turned by 10 degrees about its mid-paw point (e.g. by a box under its lowered head) is
// judged in its turned stance: the point that a usable cell of LF moves to with the robot is
// judged back onto that cell (and quarter), and the mark left where the sampling put it is
// judged where it lies in the turned frame.
TEST(EvalZoneSampling, ATurnedRobotIsJudgedInItsTurnedStance) {
  const skills::ReachZone zone = hand_zone();
  const SamplingZone z = prepare_sampling_zone(zone, zone_world_offset(zone, kStartFeet), 0.03);
  const double a = 10.0 * 3.14159265358979323846 / 180.0;
  const Eigen::Vector2d mid_world(0.09, 0.0);  // of kStartFeet's front paws
  const Eigen::Vector2d mid_zone = 0.5 * (zone.paws[0].contact_m + zone.paws[1].contact_m);
  const std::array<Eigen::Vector2d, 2> paws = front_paws_turned(mid_world, a);
  const Eigen::Vector2d cell = z.paws[0].usable.back();
  EpisodeSpec drawn;
  drawn.kind = MarkKind::zone;
  drawn.mark_m = mid_world + turn(cell - mid_zone, a);  // the cell, carried along by the turn
  StanceJudgement j = judge_in_stance(drawn, z, paws);
  EXPECT_NEAR(j.yaw_rad, a, 1e-12);
  EXPECT_LT((j.floor_m - cell).norm(), 1e-12);
  EXPECT_EQ(j.spec.kind, MarkKind::zone);
  EXPECT_EQ(j.spec.quarter, z.quarter(0, cell));
  drawn.mark_m = cell + z.world_offset_m;  // where the sampling put it, the robot unturned
  j = judge_in_stance(drawn, z, paws);
  const Eigen::Vector2d expect = mid_zone + turn(drawn.mark_m - mid_world, -a);
  EXPECT_LT((j.floor_m - expect).norm(), 1e-12);
  EXPECT_GT((j.floor_m - cell).norm(), 0.005);  // the turn moves it by more than a cell
}

// A mark is laid by the robot as it stands (lay_in_stance): paws 4 mm further back and 2 mm to
// the right of the planned stance, turned 3 degrees, carry the drawn mark along, so it is judged
// (judge_in_stance, the inverse motion) at the very cell it was drawn in, with its kind and
// quarter, and its yaw turns with the paws. The expected place is built by hand from the cell's
// offset to the paws' midpoint, turned.
TEST(EvalZoneSampling, AMarkLaidByTheStandingRobotIsJudgedWhereItWasDrawn) {
  const skills::ReachZone zone = hand_zone();
  const SamplingZone z = prepare_sampling_zone(zone, zone_world_offset(zone, kStartFeet), 0.03);
  const double a = 3.0 * 3.14159265358979323846 / 180.0;
  const Eigen::Vector2d mid_world(0.09 - 0.004, -0.002);
  const Eigen::Vector2d mid_zone = 0.5 * (zone.paws[0].contact_m + zone.paws[1].contact_m);
  const std::array<Eigen::Vector2d, 2> paws = front_paws_turned(mid_world, a);
  for (const Eigen::Vector2d& cell : {z.paws[0].usable.front(), z.paws[1].usable.back()}) {
    EpisodeSpec drawn;
    drawn.kind = MarkKind::zone;
    drawn.reachable = true;
    drawn.mark_m = cell + z.world_offset_m;  // where the sampling draws it
    drawn.mark_yaw_rad = 0.4;
    const auto [laid, yaw] = lay_in_stance(drawn, z, paws);
    EXPECT_LT((laid - (mid_world + turn(cell - mid_zone, a))).norm(), 1e-12);
    EXPECT_NEAR(yaw, 0.4 + a, 1e-12);
    EpisodeSpec as_laid = drawn;
    as_laid.mark_m = laid;
    const StanceJudgement j = judge_in_stance(as_laid, z, paws);
    EXPECT_LT((j.floor_m - cell).norm(), 1e-12);
    EXPECT_EQ(j.spec.kind, MarkKind::zone);
    EXPECT_EQ(j.spec.quarter, z.quarter(cell.y() > 0.0 ? 0 : 1, cell));
  }
}

// Zone and near-miss marks are judged against where the front paws stood in the stance: paws
// 3 mm further forward than planned move the zone 3 mm forward, so a mark drawn 1.5 mm inside
// RF's back edge is 1.5 mm outside it; paws 3 mm to the left bring a near miss 2.5 mm right of
// RF's inner edge into the zone. Far marks keep their kind.
TEST(EvalZoneSampling, MarksAreJudgedInTheStanceThePawsStoodIn) {
  const skills::ReachZone zone = hand_zone();
  const SamplingZone z = prepare_sampling_zone(zone, zone_world_offset(zone, kStartFeet), 0.03);
  EpisodeSpec drawn;
  drawn.kind = MarkKind::zone;
  drawn.reachable = true;
  drawn.quarter = "back_inner";
  drawn.mark_m = Eigen::Vector2d(0.064, -0.07) + z.world_offset_m;  // RF's back edge: 0.0625
  StanceJudgement j = judge_in_stance(drawn, z, {{{0.093, 0.07}, {0.093, -0.07}}});
  EXPECT_NEAR(j.offset_m.x(), 0.033, 1e-12);
  EXPECT_EQ(j.drawn_as, MarkKind::zone);
  EXPECT_EQ(j.spec.kind, MarkKind::near_miss);
  EXPECT_FALSE(j.spec.reachable);
  EXPECT_TRUE(j.spec.quarter.empty());
  EXPECT_NEAR(j.zone_distance_m, 0.0015, 1e-9);
  // Where the sampling put the paws, it stays in the zone.
  j = judge_in_stance(drawn, z, {{{0.09, 0.07}, {0.09, -0.07}}});
  EXPECT_EQ(j.spec.kind, MarkKind::zone);
  EXPECT_EQ(j.zone_distance_m, 0.0);

  EpisodeSpec near = drawn;
  near.kind = MarkKind::near_miss;
  near.reachable = false;
  near.quarter.clear();
  near.mark_m = Eigen::Vector2d(0.07, -0.05) + z.world_offset_m;  // RF's inner edge: -0.0525
  j = judge_in_stance(near, z, {{{0.09, 0.073}, {0.09, -0.067}}});
  EXPECT_EQ(j.drawn_as, MarkKind::near_miss);
  EXPECT_EQ(j.spec.kind, MarkKind::zone);
  EXPECT_TRUE(j.spec.reachable);
  EXPECT_EQ(j.spec.quarter, z.quarter(1, near.mark_m - j.offset_m));

  EpisodeSpec far = near;
  far.kind = MarkKind::far;
  far.mark_m = Eigen::Vector2d(0.3, 0.0);
  j = judge_in_stance(far, z, {{{0.09, 0.073}, {0.09, -0.067}}});
  EXPECT_EQ(j.spec.kind, MarkKind::far);
  EXPECT_FALSE(j.spec.reachable);
}

TEST(EvalReport, ZoneOffsetIsCheckedAgainstTheFrontPawsAtLocate) {
  json e0 = record(0, "a.yaml", true, "succeeded", 2.0, "grey");
  e0["front_paws_at_locate_m"] = {{0.092, 0.067}, {0.092, -0.067}};
  json e1 = record(1, "a.yaml", true, "succeeded", 2.0, "grey");
  e1["front_paws_at_locate_m"] = {{0.094, 0.067}, {0.094, -0.067}};
  json r = {{"configs", {"a.yaml"}}, {"success_mm", 10.0}, {"episodes", {e0, e1}}};
  r["zones"]["a.yaml"] = {{"world_offset_m", {-0.02, 0.0}}, {"front_contacts_mean_m", {0.12, 0.0}}};
  complete_report(r);
  const json& k = r["by_config"]["a.yaml"]["zone_offset_check"];
  EXPECT_NEAR(k["measured_median_m"][0].get<double>(), -0.027, 1e-12);  // 0.093 − 0.12
  EXPECT_NEAR(k["measured_median_m"][1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(k["difference_mm"].get<double>(), 7.0, 1e-9);
}

// With marks laid by the standing robot (mark_drawn_m), the check is instead how far the front
// paws' midpoint moved from laying (front_paws_in_stance_m) to locating: here 1, 3 and 5 mm.
TEST(EvalReport, LaidMarksReportHowFarThePawsMovedBeforeTheLocate) {
  json r = {{"configs", {"a.yaml"}}, {"success_mm", 10.0}, {"episodes", json::array()}};
  const double moved_mm[3] = {3.0, 1.0, 5.0};
  for (int i = 0; i < 3; ++i) {
    json e = record(i, "a.yaml", true, "succeeded", 2.0, "grey");
    e["mark_drawn_m"] = {0.12, 0.05};
    e["front_paws_in_stance_m"] = {{0.095, 0.067}, {0.095, -0.067}};
    const double d = moved_mm[i] * 1e-3 / std::sqrt(2.0);  // diagonally
    e["front_paws_at_locate_m"] = {{0.095 - d, 0.067 + d}, {0.095 - d, -0.067 + d}};
    r["episodes"].push_back(e);
  }
  r["zones"]["a.yaml"] = {{"world_offset_m", {-0.02, 0.0}}, {"front_contacts_mean_m", {0.12, 0.0}}};
  complete_report(r);
  const json& c = r["by_config"]["a.yaml"];
  EXPECT_FALSE(c.contains("zone_offset_check"));
  const json& k = c["laid_mark_check"];
  EXPECT_EQ(k["episodes"].get<int>(), 3);
  EXPECT_NEAR(k["paws_moved_median_mm"].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(k["paws_moved_max_mm"].get<double>(), 5.0, 1e-9);
}

}  // namespace
}  // namespace pawprint::sim

namespace pawprint::sim {
namespace {

// `pawprint eval merge` draws each config's zone picture with the marks of every shard, when the
// zone computed again from the config is the one the eval sampled from; a config whose zone
// changed since gets no picture (a shard's own picture is not carried over) and says why.
TEST(EvalMerge, DrawsTheZonePictureWithEveryShardsMarks) {
  const std::string config = std::string(PAWPRINT_SOURCE_DIR) + "/configs/reach_mark.yaml";
  Diagnostics d;
  const auto region = load_sampling_region(default_sampling_region_path(), d);
  ASSERT_TRUE(region) << d.to_string();
  const SamplingZone zone = sampling_zone_for(config, *region, start_geometry(config));
  const auto shard = [&](int index, const std::string& name, double cm2_off) {
    json e = record(index, config, true, "succeeded", 2.0, "grey");
    e["kind"] = "zone";
    e["quarter"] = zone_quarter_names()[0];
    const Eigen::Vector2d mark = zone.paws[0].usable.front() + zone.world_offset_m;
    e["mark_m"] = {mark.x(), mark.y()};
    json r = {{"configs", {config}},
              {"seed", 1},
              {"episodes_requested", 2},
              {"shard", name},
              {"success_mm", 10.0},
              {"unreachable_share", 0.2},
              {"max_time_s", 60.0},
              {"world_variations", "none"},
              {"region", {{"file", default_sampling_region_path().string()}}},
              {"episodes", {e}}};
    json paws = json::array();
    for (std::size_t k = 0; k < 2; ++k)
      paws.push_back({{"leg", std::string(leg_name(zone.zone.paws[k].leg))},
                      {"usable_cm2", zone.zone.paws[k].usable_cm2 + cm2_off},
                      {"usable_cells", zone.paws[k].usable.size()},
                      {"median_x_m", zone.paws[k].median_x_m},
                      {"median_abs_y_m", zone.paws[k].median_abs_y_m}});
    r["zones"][config] = {{"posture", zone.zone.posture},
                          {"world_offset_m", {zone.world_offset_m.x(), zone.world_offset_m.y()}},
                          {"picture", "eval.png"},
                          {"paws", paws}};
    complete_report(r);
    return r;
  };
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("pawprint_merge_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto merge = [&](double cm2_off, const std::string& out) {
    std::ofstream(dir / "a.json") << shard(0, "0/2", cm2_off).dump();
    std::ofstream(dir / "b.json") << shard(1, "1/2", cm2_off).dump();
    return test::run_tool("eval merge " + (dir / "a.json").string() + " " +
                              (dir / "b.json").string() + " --out " + (dir / out).string(),
                          test::Stderr::capture);
  };
  const test::ToolRun same = merge(0.0, "same");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "same" / "eval.png")) << same.err;
  ASSERT_TRUE(std::filesystem::is_regular_file(dir / "same" / "eval.json")) << same.err;
  json merged;
  std::ifstream(dir / "same" / "eval.json") >> merged;
  EXPECT_EQ(merged["zones"][config]["picture"], "eval.png");
  EXPECT_EQ(merged["episodes"].size(), 2u);

  const test::ToolRun changed = merge(1.0, "changed");
  EXPECT_FALSE(std::filesystem::exists(dir / "changed" / "eval.png"));
  EXPECT_NE(changed.err.find("no zone picture for " + config), std::string::npos) << changed.err;
  EXPECT_NE(changed.err.find("the config changed since"), std::string::npos) << changed.err;
  std::ifstream(dir / "changed" / "eval.json") >> merged;
  EXPECT_FALSE(merged["zones"][config].contains("picture"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pawprint::sim
