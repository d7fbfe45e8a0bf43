// SPDX-License-Identifier: Apache-2.0
// One conformance suite for every registered detection plugin: the Detector contract
// (detector.hpp) and the cases every detector must get right.
#include <gtest/gtest.h>

#include "detector_harness.hpp"
#include "pawprint/core/config_node.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/vision/color.hpp"

namespace pawprint {
namespace {

class DetectorConformance : public ::testing::TestWithParam<std::string> {};

CameraFrame frame_of(const Image& image) {
  CameraFrame f;
  f.image = image;
  return f;
}

// Every detector must find a clean mark and must never report what is not a mark.
bool required(const scenes::SceneSpec& s) {
  if (s.group == "hard") return false;  // built to find limits; see the plugins' READMEs
  if (s.marks.empty()) return true;     // floors, lights, orange and pink things: nothing to report
  const scenes::FlatObject& m = s.marks[0];
  return s.marks.size() == 1 && s.floor == scenes::Floor::grey && s.light == 1.0 &&
         s.noise_sigma <= 3 && s.distractors.empty() && s.lights.empty() && m.distance_m >= 0.15 &&
         m.distance_m <= 0.3 && m.size_m >= 0.025 && m.at_px.x() > 20 && m.at_px.x() < 188 &&
         m.at_px.y() > 20 && m.at_px.y() < 140 && m.depression_deg >= 35;
}

TEST_P(DetectorConformance, IsRegisteredWithASchemaWhoseDefaultsValidate) {
  const PluginInfo* info = Registry::instance().find(Detector::kStage, GetParam());
  ASSERT_NE(info, nullptr);
  EXPECT_FALSE(info->description.empty());
  Diagnostics d;
  validate_params(ConfigNode::detached(YAML::Node(), "params", d), info->schema(), GetParam());
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  const ParamSchema schema = info->schema();
  for (const ParamSpec& spec : schema.specs()) EXPECT_FALSE(spec.description.empty()) << spec.key;
  EXPECT_NE(harness::make_detector(GetParam()), nullptr);
}

TEST_P(DetectorConformance, RejectsOutOfRangeParametersAtValidation) {
  const PluginInfo* info = Registry::instance().find(Detector::kStage, GetParam());
  ASSERT_NE(info, nullptr);
  int ranged = 0;
  const ParamSchema schema = info->schema();
  for (const ParamSpec& spec : schema.specs()) {
    if (!spec.max ||
        (spec.type != pawprint::ParamType::integer && spec.type != pawprint::ParamType::number))
      continue;
    ++ranged;
    Diagnostics d;
    YAML::Node params;
    params[spec.key] = *spec.max + 1;
    validate_params(ConfigNode::detached(params, "params", d), info->schema(), GetParam());
    EXPECT_TRUE(d.has_errors()) << spec.key << " = " << *spec.max + 1 << " was accepted";
  }
  EXPECT_GT(ranged, 0) << "typed, ranged parameters";
}

TEST_P(DetectorConformance, EmptyFrameGivesNoDetectionAndNoThrow) {
  auto detector = harness::make_detector(GetParam());
  ASSERT_NE(detector, nullptr);
  Image mask;
  EXPECT_TRUE(detector->detect(CameraFrame{}, &mask).empty());
  EXPECT_TRUE(detector->detect(CameraFrame{}, nullptr).empty());
}

TEST_P(DetectorConformance, Mono8FrameIsAPluginError) {
  auto detector = harness::make_detector(GetParam());
  ASSERT_NE(detector, nullptr);
  EXPECT_THROW(detector->detect(frame_of(Image::make(20, 10, PixelFormat::mono8)), nullptr),
               PluginError);
}

TEST_P(DetectorConformance, DeterministicWithAFrameSizedBinaryMask) {
  auto detector = harness::make_detector(GetParam());
  ASSERT_NE(detector, nullptr);
  const auto& all = scenes::standard_set();
  for (std::size_t i = 0; i < all.size(); i += 5) {
    for (const Image& image : {all[i].rgb, vision::rgb_to_ycbcr_ers7(all[i].rgb)}) {
      Image m1, m2;
      const auto a = detector->detect(frame_of(image), &m1);
      const auto b = detector->detect(frame_of(image), &m2);
      const auto c = detector->detect(frame_of(image), nullptr);
      ASSERT_EQ(a.size(), b.size());
      ASSERT_EQ(a.size(), c.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].centre_px, b[k].centre_px);
        EXPECT_EQ(a[k].centre_px, c[k].centre_px);
        EXPECT_EQ(a[k].score, b[k].score);
      }
      ASSERT_EQ(m1.format, PixelFormat::mono8);
      ASSERT_EQ(m1.width, image.width);
      ASSERT_EQ(m1.height, image.height);
      EXPECT_EQ(m1.data, m2.data);
      for (int v = 0; v < m1.height; ++v) {
        for (int u = 0; u < m1.width; ++u) {
          const int x = m1.row(v)[u];
          ASSERT_TRUE(x == 0 || x == 255) << x;
        }
      }
    }
  }
}

TEST_P(DetectorConformance, OutputsAreWellFormedOnEveryScene) {
  auto detector = harness::make_detector(GetParam());
  ASSERT_NE(detector, nullptr);
  int detections = 0;
  for (const scenes::Scene& scene : scenes::standard_set()) {
    const auto found = detector->detect(frame_of(scene.rgb), nullptr);
    for (std::size_t k = 0; k < found.size(); ++k) {
      const Detection& d = found[k];
      ++detections;
      SCOPED_TRACE(scene.spec.name + " #" + std::to_string(k));
      EXPECT_GE(d.confidence, 0.0);
      EXPECT_LE(d.confidence, 1.0);
      EXPECT_GE(d.box.u_min, 0);
      EXPECT_GE(d.box.v_min, 0);
      EXPECT_LT(d.box.u_max, scene.rgb.width);
      EXPECT_LT(d.box.v_max, scene.rgb.height);
      EXPECT_LE(d.box.u_min, d.box.u_max);
      EXPECT_LE(d.box.v_min, d.box.v_max);
      EXPECT_GE(d.centre_px.x(), d.box.u_min - 0.5);
      EXPECT_LE(d.centre_px.x(), d.box.u_max + 0.5);
      EXPECT_GE(d.centre_px.y(), d.box.v_min - 0.5);
      EXPECT_LE(d.centre_px.y(), d.box.v_max + 0.5);
      EXPECT_GE(d.pixel_count, 1);
      EXPECT_LE(d.pixel_count, (d.box.u_max - d.box.u_min + 1) * (d.box.v_max - d.box.v_min + 1));
      EXPECT_TRUE(d.shape.empty() || d.shape == "disc" || d.shape == "square") << d.shape;
      if (k > 0) {
        EXPECT_GE(found[k - 1].score, d.score) << "best first";
      }
    }
  }
  EXPECT_GT(detections, 40);
}

TEST_P(DetectorConformance, RequiredCasesPassOnRgbAndYCbCrFrames) {
  auto detector = harness::make_detector(GetParam());
  ASSERT_NE(detector, nullptr);
  int with_marks = 0, without = 0;
  for (const scenes::Scene& scene : scenes::standard_set()) {
    if (!required(scene.spec)) continue;
    (scene.truth.empty() ? without : with_marks) += 1;
    for (const Image& image : {scene.rgb, vision::rgb_to_ycbcr_ers7(scene.rgb)}) {
      const harness::Outcome o = harness::score(scene, detector->detect(frame_of(image), nullptr));
      EXPECT_TRUE(o.pass) << scene.spec.name
                          << (image.format == PixelFormat::rgb8 ? " rgb" : " ycbcr") << ": found "
                          << o.found << ", matched " << o.matched << "/" << scene.truth.size()
                          << ", false " << o.false_positives << ", worst error " << o.worst_error_px
                          << " px";
    }
  }
  EXPECT_GE(with_marks, 10);
  EXPECT_GE(without, 20);
}

// The same scene as RGB and as the ERS-7's YCbCr gives the same marks (each format with its own
// default thresholds, so boundary pixels may differ: centres agree to half a pixel).
TEST_P(DetectorConformance, RgbAndYCbCrFramesAgree) {
  auto detector = harness::make_detector(GetParam());
  ASSERT_NE(detector, nullptr);
  int compared = 0, differ = 0;
  for (const scenes::Scene& scene : scenes::standard_set()) {
    const auto a = detector->detect(frame_of(scene.rgb), nullptr);
    const auto b = detector->detect(frame_of(vision::rgb_to_ycbcr_ers7(scene.rgb)), nullptr);
    // Same marks, in any order (near-equal scores may swap).
    bool same = a.size() == b.size();
    std::vector<bool> used(b.size(), false);
    for (std::size_t k = 0; same && k < a.size(); ++k) {
      same = false;
      for (std::size_t j = 0; j < b.size() && !same; ++j) {
        if (!used[j] && (a[k].centre_px - b[j].centre_px).norm() <= 0.5) used[j] = same = true;
      }
      ++compared;
    }
    if (!same) {
      ++differ;
      std::string centres;
      for (const auto* list : {&a, &b}) {
        centres += list == &a ? " rgb:" : " ycbcr:";
        for (const Detection& d : *list) {
          centres +=
              " (" + std::to_string(d.centre_px.x()) + ", " + std::to_string(d.centre_px.y()) + ")";
        }
      }
      ADD_FAILURE() << GetParam() << " " << scene.spec.name << ":" << centres;
    }
  }
  EXPECT_GT(compared, 40);
  EXPECT_EQ(differ, 0);
}

std::vector<std::string> detection_plugins() {
  return Registry::instance().names(Detector::kStage);
}

INSTANTIATE_TEST_SUITE_P(All, DetectorConformance, ::testing::ValuesIn(detection_plugins()),
                         [](const auto& info) { return info.param; });

TEST(DetectorConformanceSetup, BothBuiltInDetectorsAreRegistered) {
  const auto names = detection_plugins();
  EXPECT_NE(std::find(names.begin(), names.end(), "color_mask"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "hough_shape"), names.end());
}

}  // namespace
}  // namespace pawprint
