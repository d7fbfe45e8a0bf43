// SPDX-License-Identifier: Apache-2.0
// Every generated scene through every built-in detector, on RGB and on YCbCr frames: the measured
// table of each plugin's README (written to BUILD/detection_cases_<plugin>.md). The cases a plugin
// is known to get wrong are listed here and in its README; every other case must pass.
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "build_paths.hpp"
#include "detector_harness.hpp"
#include "pawprint/vision/color.hpp"

namespace pawprint {
namespace {

// plugin → scene → why (keep in step with plugins/detection/<plugin>/README.md).
const std::map<std::string, std::map<std::string, std::string>>& known_bad() {
  static const std::map<std::string, std::map<std::string, std::string>> table = {
      {"color_mask",
       {{"disc_15mm_at_40cm", "31 px: fewer than min_window_fill × k² = 33 pixels in any window"},
        {"square_on_red_carpet", "the floor passes the colour test: one huge region"},
        {"disc_on_red_carpet", "the floor passes the colour test: one huge region"},
        {"red_strip_only", "red tape is red: colour alone cannot reject it"},
        {"square_and_red_strip", "red tape is red: colour alone cannot reject it"},
        {"square_and_disc_touching", "touching marks are one connected region"}}},
      {"hough_shape",
       {{"square_15mm_at_40cm", "below min_area_px = 40: as small as fragments of red clutter"},
        {"disc_15mm_at_40cm", "below min_area_px = 40: as small as fragments of red clutter"},
        {"square_noise_25", "noise breaks the edges: the mark falls apart into small regions"},
        {"disc_noise_25", "noise breaks the edges: the mark falls apart into small regions"},
        {"square_and_disc_touching", "no edge between them: one region, neither shape"}}},
  };
  return table;
}

std::string cell(const harness::Outcome& o, std::size_t marks) {
  char buf[64];
  if (o.pass) {
    if (marks == 0) return "ok (none)";
    std::snprintf(buf, sizeof buf, "ok %.2f px%s", o.worst_error_px,
                  o.wrong_shape ? " (shape wrong)" : "");
    return buf;
  }
  std::snprintf(buf, sizeof buf, "FAIL %d/%zu found, %d false", o.matched, marks,
                o.false_positives);
  return buf;
}

void run_table(const std::string& plugin) {
  auto detector = harness::make_detector(plugin);
  ASSERT_NE(detector, nullptr);
  const auto& bad = known_bad().at(plugin);
  std::ofstream md(test::build_dir().string() + "/detection_cases_" + plugin + ".md");
  md << "| group | scene | RGB | YCbCr |\n|---|---|---|---|\n";
  int passed = 0, total = 0;
  std::map<std::string, std::pair<int, int>> by_group;
  std::set<std::string> failing;
  for (const scenes::Scene& scene : scenes::standard_set()) {
    CameraFrame rgb, ycc;
    rgb.image = scene.rgb;
    ycc.image = vision::rgb_to_ycbcr_ers7(scene.rgb);
    const auto a = harness::score(scene, detector->detect(rgb, nullptr));
    const auto b = harness::score(scene, detector->detect(ycc, nullptr));
    md << "| " << scene.spec.group << " | " << scene.spec.name << " | "
       << cell(a, scene.truth.size()) << " | " << cell(b, scene.truth.size()) << " |\n";
    for (const auto* o : {&a, &b}) {
      ++total;
      passed += o->pass;
      by_group[scene.spec.group].first += o->pass;
      by_group[scene.spec.group].second += 1;
    }
    if (!a.pass || !b.pass) failing.insert(scene.spec.name);
    const bool expected_bad = bad.count(scene.spec.name) > 0;
    // A detector that names shapes must name them right.
    EXPECT_EQ(a.wrong_shape + b.wrong_shape, 0)
        << plugin << " mislabels '" << scene.spec.name << "'";
    if (!expected_bad) {
      EXPECT_TRUE(a.pass && b.pass)
          << plugin << " fails '" << scene.spec.name << "' (rgb: " << cell(a, scene.truth.size())
          << ", ycbcr: " << cell(b, scene.truth.size()) << ")";
    }
  }
  std::printf("%s: %d of %d scene×format cases pass\n", plugin.c_str(), passed, total);
  for (const auto& [group, counts] : by_group) {
    std::printf("  %-12s %3d / %3d\n", group.c_str(), counts.first, counts.second);
  }
  for (const auto& [scene, why] : bad) {
    if (!failing.count(scene)) {
      std::printf(
          "  note: '%s' is listed as a known failure (%s) but passes now: update the README\n",
          scene.c_str(), why.c_str());
    }
  }
}

TEST(DetectionCases, ColorMask) { run_table("color_mask"); }
TEST(DetectionCases, HoughShape) { run_table("hough_shape"); }

}  // namespace
}  // namespace pawprint
