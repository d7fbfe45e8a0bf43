// SPDX-License-Identifier: Apache-2.0
// The floor check (pawprint/runtime/floor_check.hpp) on the detection test images (issue 19: "≥ 99
// % of real marks kept on the detection test images"). Each generated scene draws each object
// through its own homography (object plane in metres → image pixels, scene.hpp), so the exact
// floor mapping of a detection is the inverse of the homography of the object it covers: the
// check's measurements are judged against the scene's ground truth, not against a mapper's
// error. The mark model is the drawn mark's shape and size; a mark cut by the image edge is
// partly hidden (its visible fraction, from how it was drawn). The red strips of the "hard"
// group, which colour alone cannot reject (the detectors' READMEs), must be rejected.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "detector_harness.hpp"
#include "pawprint/runtime/floor_check.hpp"
#include "pawprint/vision/color.hpp"

namespace pawprint {
namespace {

/// Maps a pixel to the object plane of one drawn object (the inverse of its homography), as a
/// floor in the body frame with z = 0 and normal +z.
class HomographyMapper final : public FloorMapper {
 public:
  explicit HomographyMapper(const Eigen::Matrix3d& object_to_image)
      : image_to_object_(object_to_image.inverse()) {}
  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry&) const override {
    const Eigen::Vector3d p = image_to_object_ * Eigen::Vector3d(pixel.x(), pixel.y(), 1.0);
    FloorPoint f;
    f.point_m = Eigen::Vector3d(p.x() / p.z(), p.y() / p.z(), 0.0);
    return f;
  }

 protected:
  void on_configure(const ParamSet&) override {}

 private:
  Eigen::Matrix3d image_to_object_;
};

ViewGeometry flat_floor() {
  ViewGeometry v;
  v.floor.normal = Eigen::Vector3d::UnitZ();
  v.floor.offset_m = 0.0;
  return v;
}

MarkModel model_of(const scenes::FlatObject& o) {
  MarkModel m;
  m.shape = o.shape == scenes::Shape::square ? MarkShape::square : MarkShape::disc;
  m.size_m = o.size_m;
  return m;
}

struct Tally {
  int marks = 0, kept = 0, whole = 0, strips = 0, strips_rejected = 0;
};

void check_detector(const std::string& plugin) {
  auto detector = harness::make_detector(plugin);
  ASSERT_NE(detector, nullptr);
  ASSERT_TRUE(detector->reports_outline()) << plugin;
  Tally t;
  double worst_size = 0.0, worst_elongation = 0.0, worst_hue = 0.0;
  for (const scenes::Scene& scene : scenes::standard_set()) {
    const scenes::SceneSpec& spec = scene.spec;
    for (const bool ycbcr : {false, true}) {
      CameraFrame frame;
      frame.image = ycbcr ? vision::rgb_to_ycbcr_ers7(scene.rgb) : scene.rgb;
      const harness::Outcome scored = harness::score(scene, detector->detect(frame, nullptr));
      for (Detection d : scored.detections) {
        // The mark this detection is (within 3 px of its visible centre), else a red strip.
        int mark = -1;
        for (std::size_t k = 0; k < scene.truth.size(); ++k)
          if ((d.centre_px - scene.truth[k].centre_px).norm() <= 3.0) mark = static_cast<int>(k);
        if (mark >= 0) {
          const scenes::Truth& truth = scene.truth[static_cast<std::size_t>(mark)];
          const scenes::FlatObject& object = spec.marks[static_cast<std::size_t>(mark)];
          if (object.aspect != 1.0) continue;
          d.partly_hidden = truth.visible_fraction < 0.999;
          if (d.partly_hidden) d.hidden_by = "image edge";
          check_on_floor(d, frame.image, HomographyMapper(truth.homography), flat_floor(),
                         model_of(object));
          ++t.marks;
          t.kept += d.floor.plausible;
          t.whole += d.floor.whole;
          if (!d.partly_hidden) {
            worst_size = std::max(worst_size, std::fabs(d.floor.size_m / object.size_m - 1.0));
            worst_elongation = std::max(worst_elongation, d.floor.elongation);
          }
          if (d.floor.color_judged) {  // the class is red: hue 0
            worst_hue = std::max(worst_hue, std::min(d.floor.hue_deg, 360.0 - d.floor.hue_deg));
          }
          EXPECT_TRUE(d.floor.plausible)
              << plugin << " " << spec.name << (ycbcr ? " ycbcr" : "") << ": " << d.floor.why;
          continue;
        }
        for (const scenes::FlatObject& o : spec.distractors) {
          if (o.aspect == 1.0 || (o.at_px - d.centre_px).norm() > 20.0) continue;
          // The strip's own plane; the model: a 40 mm square, as the shipped configs declare.
          scenes::FlatObject square = o;
          square.aspect = 1.0;
          square.size_m = 0.04;
          check_on_floor(d, frame.image,
                         HomographyMapper(scenes::object_homography(o, spec.camera)), flat_floor(),
                         model_of(square));
          ++t.strips;
          t.strips_rejected += !d.floor.plausible;
          EXPECT_FALSE(d.floor.plausible) << plugin << " " << spec.name << ": kept a red strip";
          std::printf("[ strip    ] %s %s%s: %s\n", plugin.c_str(), spec.name.c_str(),
                      ycbcr ? " ycbcr" : "", d.floor.why.c_str());
        }
      }
    }
  }
  std::printf(
      "[ images   ] %s: %d of %d detected marks kept (%d judged whole; size within %.1f "
      "%%, elongation at most %.3f when whole; hue within %.1f deg of red); %d of %d red-strip "
      "detections rejected\n",
      plugin.c_str(), t.kept, t.marks, t.whole, 100.0 * worst_size, worst_elongation, worst_hue,
      t.strips_rejected, t.strips);
  EXPECT_GE(t.marks, 150) << "the set must cover many marks";
  EXPECT_GE(t.kept, t.marks * 99 / 100);
}

TEST(FloorCheckOnTestImages, ColorMaskKeepsTheMarksAndRejectsTheRedStrips) {
  check_detector("color_mask");
}
TEST(FloorCheckOnTestImages, HoughShapeKeepsTheMarksAndRejectsTheRedStrips) {
  check_detector("hough_shape");
}

}  // namespace
}  // namespace pawprint
