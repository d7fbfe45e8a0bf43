// SPDX-License-Identifier: Apache-2.0
// Both mappers in the simulator against the supervisor's ground truth (sim::FloorSurvey): the
// mapping bounds (docs/background.md §10) on a sample, a lookup table built by the survey the way
// `pawprint build-lut` builds it, and the intrinsics the survey's observations imply.
#include <gtest/gtest.h>

#include "mapping_test_support.hpp"
#include "pawprint/calibration/intrinsics_fit.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/lookup_table/table.hpp"
#include "pawprint/sim/floor_survey.hpp"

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
  std::vector<lookup_table::Sample> samples;
  for (const Eigen::Vector2d& p : survey.pixel_grid_targets(6.0, 1.0)) {
    if (const auto s = survey.observe(p)) samples.push_back({s->pixel_px, s->floor_m.head<2>()});
  }
  lookup_table::TableHeader h;
  h.width_px = 208;
  h.height_px = 160;
  h.head = survey.view().head;
  h.floor = survey.view().floor;
  lookup_table::LookupTable table(h);
  lookup_table::FillOptions fill;
  fill.radius_px = 24.0;
  lookup_table::fill_from_samples(table, samples, fill);
  EXPECT_GT(table.valid_cells(), 208 * 140);
  table.write(file);
  return test::make_mapper("lookup_table", "{ tables: [" + file.string() + "] }");
}

// The mapping targets (docs/background.md §10) on a small sample: median ≤ 2 mm, p95 ≤ 5 mm
// within 25 cm of the shoulders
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

// pawprint calibrate's fit from survey observations at three head poses recovers the intrinsics
// the simulator renders with (the mapping targets, docs/background.md §10: within 1%).
TEST(IntrinsicsFit, RecoversTheRenderedCameraFromTheSurvey) {
  std::vector<calibration::IntrinsicsObservation> obs;
  PinholeIntrinsics truth;
  for (const HeadAngles& h : {HeadAngles{-1.0, 0.0, 0.0}, HeadAngles{-0.6, 0.5, 0.0}}) {
    sim::FloorSurvey survey = make_survey(h);
    truth = survey.rendered_intrinsics();
    const CameraPose camera = view_geometry(*test::robot(), survey.joints(), h).camera;
    for (const Eigen::Vector2d& p : survey.pixel_grid_targets(16.0, 1.0)) {
      if (const auto s = survey.observe(p)) obs.push_back({s->pixel_px, s->floor_m, camera});
    }
  }
  const calibration::IntrinsicsFit fit = calibration::fit_intrinsics(obs);
  EXPECT_GT(fit.used, 150);
  EXPECT_NEAR(fit.fx_px, truth.fx_px, 0.01 * truth.fx_px);
  EXPECT_NEAR(fit.fy_px, truth.fy_px, 0.01 * truth.fy_px);
  EXPECT_NEAR(fit.cx_px, truth.cx_px, 0.01 * truth.cx_px);
  EXPECT_NEAR(fit.cy_px, truth.cy_px, 0.01 * truth.cy_px);
  // Measured: 0.04 % and 0.03 px; the centroids' quantisation is the reprojection error.
  EXPECT_NEAR(fit.fx_px, truth.fx_px, 0.002 * truth.fx_px);
  EXPECT_LT(fit.rms_reprojection_px, 0.3);
}

TEST(IntrinsicsFit, ExactForNoiseFreeProjectionsAndRejectsTooFew) {
  const PinholeIntrinsics k{208, 160, 210.0, 205.0, 100.0, 82.0, {}};
  CameraPose camera;
  camera.axes =
      view_geometry(*test::robot(), test::robot()->default_posture(), {-0.7, 0.2, 0.0}).camera.axes;
  camera.position_m = Eigen::Vector3d(0.15, 0.01, 0.08);
  std::vector<calibration::IntrinsicsObservation> obs;
  for (double x = 0.2; x < 0.6; x += 0.05) {
    for (double y = -0.2; y < 0.2; y += 0.05) {
      const Eigen::Vector3d p(x, y, -0.14);
      const auto px = test::project(ViewGeometry{HeadAngles{}, camera, FloorPlane{}}, k, p);
      if (px) obs.push_back({*px, p, camera});
    }
  }
  ASSERT_GT(obs.size(), 10u);
  const calibration::IntrinsicsFit fit = calibration::fit_intrinsics(obs);
  EXPECT_NEAR(fit.fx_px, 210.0, 1e-9);
  EXPECT_NEAR(fit.fy_px, 205.0, 1e-9);
  EXPECT_NEAR(fit.cx_px, 100.0, 1e-9);
  EXPECT_NEAR(fit.cy_px, 82.0, 1e-9);
  EXPECT_LT(fit.rms_reprojection_px, 1e-9);
  obs.resize(2);
  EXPECT_THROW(calibration::fit_intrinsics(obs), std::invalid_argument);
}

}  // namespace
}  // namespace pawprint
