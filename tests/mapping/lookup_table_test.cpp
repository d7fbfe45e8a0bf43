// SPDX-License-Identifier: Apache-2.0
// The lookup_table mapper and its file format against the calibration mapper: tables filled from
// samples of the pinhole model (written out here, independently of both mappers) must give the
// floor points the model gives, at sub-pixel positions too; another head pose is
// pose_not_calibrated; the file round-trips and bad files are clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "lookup_table.hpp"
#include "mapping_test_support.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;

const HeadAngles kHead{-0.5, 0.1, 0.0};

// Samples of the ideal pinhole camera at `head` in the standing posture: the floor points of a
// grid of floor positions, with the pixels they project to.
std::vector<lut::Sample> pinhole_samples(const ViewGeometry& view, double step_m) {
  const PinholeIntrinsics& k = test::robot()->camera().intrinsics();
  std::vector<lut::Sample> out;
  for (double x = 0.0; x <= 1.2; x += step_m) {
    for (double y = -0.8; y <= 0.8; y += step_m) {
      const double z =
          (view.floor.offset_m - view.floor.normal.x() * x - view.floor.normal.y() * y) /
          view.floor.normal.z();
      const auto px = test::project(view, k, {x, y, z});
      if (px) out.push_back({*px, {x, y}});
    }
  }
  return out;
}

lut::LookupTable synthetic_table(const HeadAngles& head, double step_m = 0.004) {
  const ViewGeometry view = view_geometry(*test::robot(), test::robot()->default_posture(), head);
  const PinholeIntrinsics& k = test::robot()->camera().intrinsics();
  lut::TableHeader h;
  h.width_px = k.width_px;
  h.height_px = k.height_px;
  h.head = head;
  h.floor = view.floor;
  h.built_by = "lookup_table_test: pinhole samples";
  lut::LookupTable t(h);
  const auto samples = pinhole_samples(view, step_m);
  t.header().samples = static_cast<int>(samples.size());
  lut::fill_from_samples(t, samples);
  return t;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("pawprint_lut_test_" + std::to_string(::getpid()) + name);
}

TEST(LookupTable, FilledFromPinholeSamplesMatchesTheCalibrationMapper) {
  const lut::LookupTable t = synthetic_table(kHead);
  const fs::path file = temp_file("a.lut");
  t.write(file);
  auto table_mapper = test::make_mapper("lookup_table", "{ tables: [" + file.string() + "] }");
  auto calibration = test::make_mapper("calibration", "{}");
  const ViewGeometry view = view_geometry(*test::robot(), test::robot()->default_posture(), kHead);
  std::mt19937 rng(3);
  int compared = 0;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector2d px(std::uniform_real_distribution<double>(-0.5, 207.5)(rng),
                             std::uniform_real_distribution<double>(-0.5, 159.5)(rng));
    const FloorPoint a = calibration->to_floor(px, view);
    const FloorPoint b = table_mapper->to_floor(px, view);
    if (!a.ok() || !b.ok()) continue;
    // Within 25 cm of the body origin's floor point the error must be far below a millimetre
    // (float32 cells, bilinear between exact cells of a smooth map).
    if (a.point_m.head<2>().norm() > 0.4) continue;
    worst = std::max(worst, (a.point_m - b.point_m).norm());
    ++compared;
  }
  EXPECT_GT(compared, 800);
  EXPECT_LT(worst, 5e-4);
  // Well below the horizon, the table covers the image (not sampled only near the edges).
  EXPECT_GT(t.valid_cells(), 208 * 60);
  fs::remove(file);
}

TEST(LookupTable, CellsAboveTheHorizonAndOutsideTheSamplesHaveNoFloorPoint) {
  const lut::LookupTable t = synthetic_table(HeadAngles{});  // looks straight ahead
  const ViewGeometry view =
      view_geometry(*test::robot(), test::robot()->default_posture(), HeadAngles{});
  auto calibration = test::make_mapper("calibration", "{ max_range_m: 5.0 }");
  // The top rows see the sky: the calibration model agrees.
  EXPECT_EQ(t.lookup(100.0, 10.0).status, MappingStatus::above_horizon);
  EXPECT_EQ(calibration->to_floor({100.0, 10.0}, view).status, MappingStatus::above_horizon);
  // Just below the horizon the floor is farther than the samples (1.2 m): not sampled.
  bool found_far = false;
  for (int v = 0; v < 160 && !found_far; ++v) {
    const FloorPoint f = calibration->to_floor({103.5, static_cast<double>(v)}, view);
    if (f.ok() && f.point_m.x() > 2.0) {
      EXPECT_EQ(t.lookup(103.5, v).status, MappingStatus::out_of_range) << "v=" << v;
      found_far = true;
    }
  }
  EXPECT_TRUE(found_far);
  EXPECT_EQ(t.lookup(-0.6, 150.0).status, MappingStatus::outside_image);
  EXPECT_EQ(t.lookup(10.0, 159.6).status, MappingStatus::outside_image);
  EXPECT_EQ(t.lookup(207.5, 159.5).status, MappingStatus::ok);  // image corner: edge cells
}

TEST(LookupTable, PicksTheTableOfTheHeadPoseAndElseReportsPoseNotCalibrated) {
  const HeadAngles other{-0.9, -0.3, 0.2};
  const fs::path a = temp_file("p1.lut"), b = temp_file("p2.lut");
  synthetic_table(kHead, 0.006).write(a);
  synthetic_table(other, 0.006).write(b);
  auto mapper = test::make_mapper("lookup_table", "{ tables: [" + a.string() + ", " + b.string() +
                                                      "], head_tolerance_rad: 0.01 }");
  auto calibration = test::make_mapper("calibration", "{}");
  const JointVector stand = test::robot()->default_posture();
  for (const HeadAngles& head :
       {kHead, other, HeadAngles{other.tilt_rad + 0.009, other.pan_rad, other.nod_rad}}) {
    const ViewGeometry view = view_geometry(*test::robot(), stand, head);
    const FloorPoint f = mapper->to_floor({104.0, 140.0}, view);
    ASSERT_TRUE(f.ok()) << f.reason;
    // Within tolerance the table of the nearby pose is used: a 9 mrad tilt moves the point a bit.
    EXPECT_LT((f.point_m - calibration->to_floor({104.0, 140.0}, view).point_m).norm(), 0.01);
  }
  // The calibration mapper follows a pose the tables do not have; the table mapper says so.
  for (const HeadAngles& head : {HeadAngles{kHead.tilt_rad + 0.02, kHead.pan_rad, kHead.nod_rad},
                                 HeadAngles{kHead.tilt_rad, kHead.pan_rad - 0.3, kHead.nod_rad}}) {
    const ViewGeometry view = view_geometry(*test::robot(), stand, head);
    EXPECT_TRUE(calibration->to_floor({104.0, 140.0}, view).ok());
    const FloorPoint f = mapper->to_floor({104.0, 140.0}, view);
    EXPECT_EQ(f.status, MappingStatus::pose_not_calibrated);
    EXPECT_NE(f.reason.find("no lookup table"), std::string::npos);
  }
  // A lower body (another stance) is not the table's either.
  ViewGeometry low = view_geometry(*test::robot(), stand, kHead);
  low.floor.offset_m += 0.02;
  EXPECT_EQ(mapper->to_floor({104.0, 140.0}, low).status, MappingStatus::pose_not_calibrated);
  fs::remove(a);
  fs::remove(b);
}

TEST(LookupTable, FileRoundTripsHeaderAndCells) {
  lut::TableHeader h;
  h.width_px = 5;
  h.height_px = 3;
  h.head = {-0.1, 0.2, 0.3};
  h.floor.normal = Eigen::Vector3d(0.01, 0.0, 1.0).normalized();
  h.floor.offset_m = -0.14;
  h.body_height_m = 0.14;
  h.fx_px = 201.5;
  h.robot = "ers7";
  h.world = "grey";
  h.built_by = "hand";
  h.samples = 7;
  lut::LookupTable t(h);
  t.set(1, 2, 0.25f, -0.125f);
  t.set_none(2, 2, lut::CellReason::above_horizon);
  const fs::path file = temp_file("rt.lut");
  t.write(file);
  EXPECT_EQ(fs::file_size(file) > 5 * 3 * 8, true);
  const lut::LookupTable r = lut::LookupTable::read(file);
  EXPECT_EQ(r.width(), 5);
  EXPECT_EQ(r.height(), 3);
  EXPECT_DOUBLE_EQ(r.header().head.nod_rad, 0.3);
  EXPECT_NEAR(r.header().floor.normal.x(), h.floor.normal.x(), 1e-15);
  EXPECT_DOUBLE_EQ(r.header().floor.offset_m, -0.14);
  EXPECT_DOUBLE_EQ(r.header().fx_px, 201.5);
  EXPECT_EQ(r.header().world, "grey");
  EXPECT_EQ(r.header().samples, 7);
  EXPECT_EQ(r.cell(1, 2)[0], 0.25f);
  EXPECT_EQ(r.cell(1, 2)[1], -0.125f);
  EXPECT_FALSE(r.valid(2, 2));
  EXPECT_EQ(r.cell(2, 2)[1], 0.0f);
  EXPECT_FALSE(r.valid(0, 0));
  EXPECT_EQ(r.valid_cells(), 1);
  fs::remove(file);
}

TEST(LookupTable, BadFilesAreClearErrors) {
  const fs::path file = temp_file("bad.lut");
  auto expect_error = [&](const std::string& content, const std::string& words) {
    std::ofstream(file, std::ios::binary) << content;
    try {
      (void)lut::LookupTable::read(file);
      ADD_FAILURE() << "no error for: " << content.substr(0, 40);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error("hello\n", "end_header");
  expect_error("pawprint_lut: 2\nend_header\n", "format version 2");
  expect_error("pawprint_lut: 1\nwidth_px: 4\nend_header\n", "height_px");
  expect_error(
      "pawprint_lut: 1\nwidth_px: 2\nheight_px: 2\nhead_rad: [0, 0, 0]\nfloor_normal: [0, 0, 1]\n"
      "floor_offset_m: -0.1\nbody_height_m: 0.1\ncamera: {}\nend_header\nshort",
      "body is not 2x2x2 float32");
  // In a config: the mapper names the parameter and the file.
  try {
    test::make_mapper("lookup_table", "{ tables: [" + file.string() + "] }");
    ADD_FAILURE() << "no error";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("tables: " + file.string()), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(test::make_mapper("lookup_table", "{ tables: [] }"), PluginError);
  fs::remove(file);
}

}  // namespace
}  // namespace pawprint
