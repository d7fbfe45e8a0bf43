// SPDX-License-Identifier: Apache-2.0
// Both mappers in the simulator against the supervisor's ground truth (sim::FloorSurvey): the
// accuracy bounds of issue 6 on a small sample, a lookup table built by the survey the way
// `pawprint build-lut` builds it, and the intrinsics the survey's observations imply.
#include <gtest/gtest.h>

#include "floor_survey.hpp"
#include "lookup_table.hpp"
#include "mapping_test_support.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;

const HeadAngles kHead{-1.0, 0.0, 0.0};

sim::FloorSurvey make_survey(const HeadAngles& head) {
  Diagnostics d;
  auto world = sim::load_world(
      std::string(PAWPRINT_SOURCE_DIR) + "/configs/worlds/grey_floor_red_mark.yaml", d);
  EXPECT_TRUE(world) << d.to_string();
  JointVector joints = test::robot()->default_posture();
  set_head_angles(joints, head);
  return sim::FloorSurvey(test::robot(), *world, joints);
}

TEST(FloorSurvey, ObservationsAreWhereTheRenderingCameraProjectsTheDisc) {
  sim::FloorSurvey survey = make_survey(kHead);
  const PinholeIntrinsics k = survey.rendered_intrinsics();
  int seen = 0;
  Eigen::Vector2d mean_offset = Eigen::Vector2d::Zero();
  int rows[8] = {};
  for (const Eigen::Vector2d& p : survey.pixel_grid_targets(10.0, 1.0)) {
    const auto s = survey.observe(p);
    if (!s) continue;
    ++seen;
    rows[static_cast<int>(s->pixel_px.y() / 20)]++;
    // The floor point projected with the rendering camera: the pixel that sees it, within the
    // centroid's quantisation noise.
    const ViewGeometry& v = survey.view();
    const auto px = test::project(v, k, s->floor_m);
    ASSERT_TRUE(px) << s->floor_m.transpose();
    const Eigen::Vector2d offset = s->pixel_px - *px;
    EXPECT_LT(offset.norm(), 0.4) << s->pixel_px.transpose();
    mean_offset += offset;
  }
  std::string hist;
  for (int r : rows) hist += std::to_string(r) + " ";
  // The whole image below the horizon (it looks 57° down) is surveyed, top to bottom.
  EXPECT_GT(seen, 280) << hist;
  for (int r : rows) EXPECT_GT(r, 25) << hist;
  // Centroids are unbiased to a small fraction of a pixel.
  EXPECT_LT((mean_offset / seen).norm(), 0.05);
}

std::unique_ptr<FloorMapper> built_table_mapper(sim::FloorSurvey& survey, const fs::path& file) {
  // What `pawprint build-lut --step-px 6` does, on a coarser grid.
  std::vector<lut::Sample> samples;
  for (const Eigen::Vector2d& p : survey.pixel_grid_targets(6.0, 1.0)) {
    if (const auto s = survey.observe(p)) samples.push_back({s->pixel_px, s->floor_m.head<2>()});
  }
  lut::TableHeader h;
  h.width_px = 208;
  h.height_px = 160;
  h.head = survey.view().head;
  h.floor = survey.view().floor;
  lut::LookupTable table(h);
  lut::FillOptions fill;
  fill.radius_px = 24.0;
  lut::fill_from_samples(table, samples, fill);
  EXPECT_GT(table.valid_cells(), 208 * 140);
  table.write(file);
  return test::make_mapper("lookup_table", "{ tables: [" + file.string() + "] }");
}

// Issue 6's bounds on a small sample: median ≤ 2 mm, p95 ≤ 5 mm within 25 cm of the shoulders
// with the true pixel, for both mappers at the table's pose.
TEST(MappingAccuracy, BothMappersMeetTheBoundsWithTheTruePixel) {
  sim::FloorSurvey survey = make_survey(kHead);
  auto calibration = test::make_mapper("calibration", "{}");
  const fs::path file =
      fs::temp_directory_path() / ("pawprint_survey_test_" + std::to_string(::getpid()) + ".lut");
  auto table = built_table_mapper(survey, file);
  sim::AccuracyOptions options;
  options.samples = 60;
  options.seed = 5;
  for (const FloorMapper* mapper : {calibration.get(), table.get()}) {
    const sim::AccuracyReport r = sim::measure_accuracy(survey, *mapper, nullptr, options);
    EXPECT_EQ(r.placed, 60);
    EXPECT_EQ(r.not_mapped_true, 0);
    EXPECT_GT(r.true_pixel_near.count, 40);
    EXPECT_LE(r.true_pixel_near.median_m, 0.002);
    EXPECT_LE(r.true_pixel_near.p95_m, 0.005);
    EXPECT_LE(r.true_pixel.p95_m, 0.005);
  }
  // Another head pose: the calibration mapper follows it, the table does not have it.
  JointVector joints = survey.joints();
  set_head_angles(joints, HeadAngles{-0.8, 0.3, 0.0});
  const ViewGeometry other = view_geometry(*test::robot(), joints, head_angles(joints));
  EXPECT_TRUE(calibration->to_floor({104.0, 120.0}, other).ok());
  EXPECT_EQ(table->to_floor({104.0, 120.0}, other).status, MappingStatus::pose_not_calibrated);
  fs::remove(file);
}

}  // namespace
}  // namespace pawprint
