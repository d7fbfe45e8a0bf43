// SPDX-License-Identifier: Apache-2.0
// The example plugin's own tests, as a plugin author would write them: load the built library the
// way a config's `plugins.load` does, make the detector through the registry with validated
// parameters, and run it on frames whose answer is known because the test drew them.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "pawprint/core/config_node.hpp"
#include "pawprint/core/detector.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/plugin_library.hpp"
#include "pawprint/runtime/registry.hpp"

namespace {

std::unique_ptr<pawprint::Detector> make_detector(const std::string& params_yaml) {
  static const std::vector<std::string> loaded =
      pawprint::load_plugin_library(RED_CENTROID_LIBRARY);
  EXPECT_EQ(loaded, std::vector<std::string>{"detection/red_centroid"});
  const pawprint::PluginInfo* info =
      pawprint::Registry::instance().find(pawprint::Detector::kStage, "red_centroid");
  if (info == nullptr) return nullptr;
  pawprint::Diagnostics diagnostics;
  const pawprint::ParamSet params = pawprint::validate_params(
      pawprint::ConfigNode::detached(YAML::Load(params_yaml), "params", diagnostics),
      info->schema(), "detection plugin 'red_centroid'");
  EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
  auto detector = pawprint::Registry::instance().create<pawprint::Detector>("red_centroid");
  detector->configure(params, {});
  detector->activate();
  return detector;
}

// A grey frame with a red rectangle [u0, u1) × [v0, v1).
pawprint::CameraFrame frame_with_red(int u0, int v0, int u1, int v1) {
  pawprint::CameraFrame frame;
  frame.image = pawprint::Image::make(64, 48, pawprint::PixelFormat::rgb8);
  for (int v = 0; v < frame.image.height; ++v) {
    std::uint8_t* p = frame.image.row(v);
    for (int u = 0; u < frame.image.width; ++u, p += 3) {
      const bool red = u >= u0 && u < u1 && v >= v0 && v < v1;
      p[0] = red ? 200 : 120;
      p[1] = red ? 40 : 120;
      p[2] = red ? 30 : 120;
    }
  }
  return frame;
}

TEST(RedCentroid, FindsTheCentroidOfADrawnRectangle) {
  auto detector = make_detector("{margin: 60, min_pixels: 10}");
  ASSERT_NE(detector, nullptr);
  const auto marks = detector->detect(frame_with_red(10, 20, 18, 26), nullptr);
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_DOUBLE_EQ(marks[0].centre_px.x(), 13.5);  // pixel centres 10..17
  EXPECT_DOUBLE_EQ(marks[0].centre_px.y(), 22.5);  // 20..25
  EXPECT_EQ(marks[0].pixel_count, 8 * 6);
}

TEST(RedCentroid, TooFewRedPixelsIsNoMark) {
  auto detector = make_detector("{min_pixels: 49}");
  ASSERT_NE(detector, nullptr);
  EXPECT_TRUE(detector->detect(frame_with_red(10, 20, 18, 26), nullptr).empty());  // 48 pixels
}

TEST(RedCentroid, AMarginAboveTheRednessFindsNothing) {
  auto detector = make_detector("{margin: 170}");  // 200 - 40 = 160 < 170
  ASSERT_NE(detector, nullptr);
  EXPECT_TRUE(detector->detect(frame_with_red(10, 20, 18, 26), nullptr).empty());
}

TEST(RedCentroid, RefusesFramesThatAreNotRgb) {
  auto detector = make_detector("{}");
  ASSERT_NE(detector, nullptr);
  pawprint::CameraFrame frame;
  frame.image = pawprint::Image::make(8, 8, pawprint::PixelFormat::mono8);
  EXPECT_THROW(detector->detect(frame, nullptr), pawprint::PluginError);
}

}  // namespace
