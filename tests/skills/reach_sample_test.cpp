// SPDX-License-Identifier: Apache-2.0
// Issue 7's CI sample: a small deterministic batch of the shipped main job
// (configs/reach_mark.yaml) on the simulator, judged by the simulator's ground truth, against the
// issue's bounds: every reachable mark within 10 mm (≥ 98 % of 10 is all 10), median ≤ 4 mm,
// p95 ≤ 8 mm, no falls, every out-of-reach mark ends `unreachable`.
//
// The sampling is written out here: it mirrors `pawprint eval`'s (same per-(seed, index) draw,
// same regions), which lives inside tools/pawprint/commands/eval.cpp, not in a header.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "episode.hpp"

namespace pawprint::sim {
namespace {

// The region the reach stance sees and reaches (world frame, robot at the origin facing +x;
// x <= 0.108: farther needs more than the reach after the balance shift; |y| >= 0.042: nearer
// the paw line the hover path leaves the elevator limit),
// docs/reach_mark.md "The reach stance and the reachable region"; and far out of any reach.
constexpr double kReachXMin = 0.10, kReachXMax = 0.108;
constexpr double kReachAbsYMin = 0.042, kReachAbsYMax = 0.055;
constexpr double kFarXMin = 0.28, kFarXMax = 0.36, kFarAbsYMax = 0.08;
constexpr double kUnreachableShare = 0.2;

struct Draw {
  bool far = false;
  Eigen::Vector2d mark;
  double yaw_rad = 0.0;
};

Draw draw(std::uint64_t seed, int index) {
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(index));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Draw d;
  d.far = u(rng) < kUnreachableShare;
  const double side = u(rng) < 0.5 ? 1.0 : -1.0;
  if (d.far) {
    d.mark = {kFarXMin + u(rng) * (kFarXMax - kFarXMin), side * u(rng) * kFarAbsYMax};
  } else {
    d.mark = {kReachXMin + u(rng) * (kReachXMax - kReachXMin),
              side * (kReachAbsYMin + u(rng) * (kReachAbsYMax - kReachAbsYMin))};
  }
  d.yaw_rad = u(rng) * M_PI / 2.0;
  return d;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double k = p * (v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(k));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (k - i) * (v[j] - v[i]);
}

TEST(Issue7CiSample, TenEpisodesOfTheMainJobMeetTheIssueBounds) {
  const std::filesystem::path config =
      std::filesystem::path(PAWPRINT_SOURCE_DIR) / "configs/reach_mark.yaml";
  const std::uint64_t seed = 2;  // its first 10 draws hold 2 out-of-reach marks
  std::vector<double> errors_mm;
  int far = 0;
  for (int i = 0; i < 10; ++i) {
    const Draw d = draw(seed, i);
    EpisodeOptions o;
    o.max_time_s = 40.0;
    o.mark_position_m = d.mark;
    o.mark_yaw_rad = d.yaw_rad;
    o.seed = seed + static_cast<std::uint64_t>(i);
    const EpisodeResult r = run_episode(config, o);
    const std::string where = "episode " + std::to_string(i) + ", mark (" +
                              std::to_string(d.mark.x()) + ", " + std::to_string(d.mark.y()) +
                              "): " + r.outcome + ": " + r.reason;
    EXPECT_FALSE(r.fell) << where;
    if (d.far) {
      ++far;
      EXPECT_EQ(r.outcome, "unreachable") << where;
      continue;
    }
    EXPECT_EQ(r.outcome, "succeeded") << where;
    ASSERT_TRUE(r.paw_to_mark_m) << where;
    EXPECT_TRUE(r.paw_in_contact) << where;
    EXPECT_LE(*r.paw_to_mark_m, 0.010) << where;
    errors_mm.push_back(*r.paw_to_mark_m * 1e3);
    std::printf("[ episode  ] %d: %.1f mm (located within %.1f mm)\n", i, errors_mm.back(),
                r.locate_error_m.value_or(-1.0) * 1e3);
  }
  ASSERT_GE(errors_mm.size(), 5u) << "the draw must give reachable marks";
  EXPECT_GE(far, 1) << "the draw must give an out-of-reach mark";
  const double median = percentile(errors_mm, 0.5), p95 = percentile(errors_mm, 0.95);
  std::printf("[ sample   ] %zu reachable: median %.2f mm, p95 %.2f mm; %d out of reach\n",
              errors_mm.size(), median, p95, far);
  EXPECT_LE(median, 4.0);
  EXPECT_LE(p95, 8.0);
}

}  // namespace
}  // namespace pawprint::sim
