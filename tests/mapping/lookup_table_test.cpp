// SPDX-License-Identifier: Apache-2.0
// The lookup_table mapper and its file format against the calibration mapper: tables filled from
// samples of the pinhole model (written out here, independently of both mappers) must give the
// floor points the model gives, at sub-pixel positions too; another head pose is
// pose_not_calibrated; the file round-trips and bad files are clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include <Eigen/Geometry>

#include "mapping_test_support.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/lookup_table/table.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;

const HeadAngles kHead{-0.5, 0.1, 0.0};

// Samples of the ideal pinhole camera at `head` in the standing posture: the floor points of a
// grid of floor positions, with the pixels they project to.
std::vector<lookup_table::Sample> pinhole_samples(const ViewGeometry& view, double step_m) {
  const PinholeIntrinsics& k = test::robot()->camera().intrinsics();
  std::vector<lookup_table::Sample> out;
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

lookup_table::LookupTable synthetic_table(const HeadAngles& head, double step_m = 0.004) {
  const ViewGeometry view = view_geometry(*test::robot(), test::robot()->default_posture(), head);
  const PinholeIntrinsics& k = test::robot()->camera().intrinsics();
  lookup_table::TableHeader h;
  h.width_px = k.width_px;
  h.height_px = k.height_px;
  h.head = head;
  h.floor = view.floor;
  h.built_by = "lookup_table_test: pinhole samples";
  lookup_table::LookupTable t(h);
  const auto samples = pinhole_samples(view, step_m);
  t.header().samples = static_cast<int>(samples.size());
  lookup_table::fill_from_samples(t, samples);
  return t;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("pawprint_lut_test_" + std::to_string(::getpid()) + name);
}

TEST(LookupTable, FilledFromPinholeSamplesMatchesTheCalibrationMapper) {
  const lookup_table::LookupTable t = synthetic_table(kHead);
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

TEST(LookupTable, NearestInterpolationUsesTheCellOfThePixel) {
  const lookup_table::LookupTable t = synthetic_table(kHead);
  const fs::path file = temp_file("n.lut");
  t.write(file);
  auto nearest = test::make_mapper("lookup_table",
                                   "{ tables: [" + file.string() + "], interpolation: nearest }");
  auto calibration = test::make_mapper("calibration", "{}");
  const ViewGeometry view = view_geometry(*test::robot(), test::robot()->default_posture(), kHead);
  std::mt19937 rng(5);
  int compared = 0;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const double u = std::uniform_real_distribution<double>(-0.5, 207.5)(rng);
    const double v = std::uniform_real_distribution<double>(-0.5, 159.5)(rng);
    // The pixel whose square [i−½, i+½) contains the point, the far edge in the last one.
    const int i_px = std::min(static_cast<int>(std::floor(u + 0.5)), 207);
    const int j_px = std::min(static_cast<int>(std::floor(v + 0.5)), 159);
    const float* cell = t.cell(i_px, j_px);
    const lookup_table::Lookup l = t.nearest(u, v);
    if (std::isnan(cell[0])) {
      EXPECT_NE(l.status, MappingStatus::ok);
      continue;
    }
    ASSERT_EQ(l.status, MappingStatus::ok);
    EXPECT_EQ(l.x_m, cell[0]);
    EXPECT_EQ(l.y_m, cell[1]);
    const FloorPoint a = calibration->to_floor({u, v}, view);
    const FloorPoint b = nearest->to_floor({u, v}, view);
    if (!b.ok()) {  // a valid cell beyond max_range_m (1 m; the samples reach 1.2 m)
      EXPECT_EQ(b.status, MappingStatus::out_of_range) << b.reason;
      EXPECT_GT(std::hypot(cell[0], cell[1]), 1.0);
      continue;
    }
    if (!a.ok() || a.point_m.head<2>().norm() > 0.4) continue;
    worst = std::max(worst, (a.point_m - b.point_m).norm());
    ++compared;
  }
  EXPECT_GT(compared, 800);
  // Off by up to half a pixel: within 40 cm a pixel spans a few millimetres of floor, and more
  // than the bilinear bound (0.5 mm), or it would not be nearest.
  EXPECT_LT(worst, 0.006);
  EXPECT_GT(worst, 5e-4);
  EXPECT_EQ(t.nearest(-0.6, 10.0).status, MappingStatus::outside_image);
  EXPECT_EQ(t.nearest(100.0, std::nan("")).status, MappingStatus::outside_image);
  fs::remove(file);
}

// to_floor_batch must give exactly what to_floor gives, pixel by pixel, for every mapper and
// every status: inside and outside the image, above the horizon, out of range, another pose.
// Bit-for-bit: lookup_table's bilinear batch has its own SIMD kernel (on x86-64 with AVX2), which
// must do the same arithmetic as the scalar lookup; it maps groups of four pixels that are all
// ok, so each case also maps a run of pixels that are.
TEST(FloorMapperBatch, GivesWhatToFloorGivesForEachPixel) {
  const fs::path file = temp_file("b.lut");
  lookup_table::LookupTable table = synthetic_table(kHead);
  // A floor tilted both ways, so z = z0 + dz_dx x + dz_dy y has two non-zero slopes whose
  // rounding shows an evaluation-order difference (the table's x, y need not fit it here).
  table.header().floor.normal = Eigen::Vector3d(0.07, -0.05, 1.0).normalized();
  table.write(file);
  const std::string tables = "tables: [" + file.string() + "]";
  struct Case {
    std::string name, params;
  };
  const std::vector<Case> cases = {
      {"calibration", "{}"},
      {"calibration", "{ k1: -0.1, k2: 0.02, max_range_m: 0.5 }"},
      {"lookup_table", "{ " + tables + " }"},
      {"lookup_table", "{ " + tables + ", max_range_m: 0.5 }"},
      {"lookup_table", "{ " + tables + ", interpolation: nearest, max_range_m: 0.5 }"},
  };
  const JointVector stand = test::robot()->default_posture();
  std::vector<ViewGeometry> views = {view_geometry(*test::robot(), stand, kHead),
                                     view_geometry(*test::robot(), stand, HeadAngles{})};
  // The views stand on the table's tilted floor: a table matches only at its own attitude.
  for (ViewGeometry& v : views) v.floor.normal = table.header().floor.normal;
  std::mt19937 rng(7);
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < 4000; ++i) {
    pixels.emplace_back(std::uniform_real_distribution<double>(-5.0, 213.0)(rng),
                        std::uniform_real_distribution<double>(-5.0, 165.0)(rng));
  }
  // The image's edges and pixel centres, where lookup() clamps and the cell index steps.
  for (const double u : {-0.5, 0.0, 0.5, 103.0, 206.0, 206.5, 207.0, 207.5}) {
    for (const double v : {-0.5, 0.0, 80.0, 158.0, 158.5, 159.0, 159.5}) pixels.emplace_back(u, v);
  }
  pixels.emplace_back(std::nan(""), 80.0);  // 4057 pixels: the last group of four is partial
  for (const Case& c : cases) {
    auto mapper = test::make_mapper(c.name, c.params);
    std::map<MappingStatus, int> seen;
    for (const ViewGeometry& view : views) {
      std::vector<Eigen::Vector2d> all = pixels;
      for (int v = 0; v < 160; v += 3) {  // a run of pixels that all map, in scan order
        for (int u = 0; u < 208; u += 3) {
          const Eigen::Vector2d p(u + 0.37, v + 0.61);
          if (mapper->to_floor(p, view).ok()) all.push_back(p);
        }
      }
      std::vector<FloorSample> batch(all.size());
      mapper->to_floor_batch(all.data(), all.size(), view, batch.data());
      for (std::size_t i = 0; i < all.size(); ++i) {
        const FloorPoint one = mapper->to_floor(all[i], view);
        ASSERT_EQ(batch[i].status, one.status) << c.name << " " << c.params << " pixel " << i;
        ASSERT_EQ(batch[i].point_m, one.point_m) << c.name << " " << c.params << " pixel " << i;
        ++seen[one.status];
      }
    }
    // ok, outside_image and at least one of above_horizon / out_of_range / pose_not_calibrated:
    // the comparison covers more than the easy case.
    EXPECT_GE(seen.size(), 3u) << c.name << " " << c.params;
    EXPECT_GT(seen[MappingStatus::ok], 500) << c.name << " " << c.params;
  }
  fs::remove(file);
}

TEST(LookupTable, CellsAboveTheHorizonAndOutsideTheSamplesHaveNoFloorPoint) {
  const lookup_table::LookupTable t = synthetic_table(HeadAngles{});  // looks straight ahead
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
    // Within tolerance the table of the nearby pose is used, in the view's camera (follow_view):
    // as the pinhole model maps, to the table's interpolation error.
    EXPECT_LT((f.point_m - calibration->to_floor({104.0, 140.0}, view).point_m).norm(), 5e-4);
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
  // As built (follow_view false), a lower body (another stance) is not the table's either.
  auto as_built = test::make_mapper("lookup_table", "{ tables: [" + a.string() + ", " + b.string() +
                                                        "], head_tolerance_rad: 0.01, "
                                                        "follow_view: false }");
  ViewGeometry low = view_geometry(*test::robot(), stand, kHead);
  low.floor.offset_m += 0.02;
  EXPECT_EQ(as_built->to_floor({104.0, 140.0}, low).status, MappingStatus::pose_not_calibrated);
  // Nor is the same height pitched 0.05 rad nose down (reach_crouch and reach_stance are both
  // 110 mm high), while 0.01 rad is within the default attitude tolerance (0.02 rad).
  const auto pitched = [&](double pitch_rad) {
    ViewGeometry v = view_geometry(*test::robot(), stand, kHead);
    v.floor.normal = Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) * v.floor.normal;
    return v;
  };
  EXPECT_EQ(as_built->to_floor({104.0, 140.0}, pitched(0.05)).status,
            MappingStatus::pose_not_calibrated);
  EXPECT_TRUE(as_built->to_floor({104.0, 140.0}, pitched(0.01)).ok());
  // Following the view (the default), the table fixes the pixel's ray and the ray meets the
  // view's floor: a lower or pitched body maps as the pinhole model maps it there.
  for (const ViewGeometry& v : {low, pitched(0.05)}) {
    const FloorPoint f = mapper->to_floor({104.0, 140.0}, v);
    ASSERT_TRUE(f.ok()) << f.reason;
    EXPECT_LT((f.point_m - calibration->to_floor({104.0, 140.0}, v).point_m).norm(), 5e-4);
  }
  // The mapper names the poses it maps from: its tables'.
  const std::vector<HeadAngles> poses = mapper->fixed_head_poses();
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses[0].tilt_rad, kHead.tilt_rad);
  EXPECT_DOUBLE_EQ(poses[1].pan_rad, other.pan_rad);
  EXPECT_TRUE(calibration->fixed_head_poses().empty());
  fs::remove(a);
  fs::remove(b);
}

// Within the tolerances the view is not the table's: the head servos sag (~0.016 rad) and a
// weight shift tilts and lowers the body. With follow_view the table, built in the standing
// posture at kHead, must map as the pinhole model does in the view as it is; with it off it keeps
// the table's view and is millimetres off.
TEST(LookupTable, FollowsTheViewItMapsIn) {
  const fs::path file = temp_file("s.lut");
  synthetic_table(kHead).write(file);
  const std::string tables = "{ tables: [" + file.string() + "], head_tolerance_rad: 0.02";
  auto follows = test::make_mapper("lookup_table", tables + " }");
  auto as_built = test::make_mapper("lookup_table", tables + ", follow_view: false }");
  auto calibration = test::make_mapper("calibration", "{}");
  const JointVector stand = test::robot()->default_posture();
  // The head sagged 0.016 rad in tilt and off by 0.012 rad in pan.
  ViewGeometry sagged =
      view_geometry(*test::robot(), stand,
                    HeadAngles{kHead.tilt_rad - 0.016, kHead.pan_rad + 0.012, kHead.nod_rad});
  // 0.012 rad nose down and rolled 0.008 rad, body 3 mm lower (offset is −height).
  ViewGeometry shifted = view_geometry(*test::robot(), stand, kHead);
  shifted.floor.normal = (Eigen::AngleAxisd(0.012, Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(0.008, Eigen::Vector3d::UnitX()) * shifted.floor.normal)
                             .normalized();
  shifted.floor.offset_m += 0.003;
  ViewGeometry both = sagged;
  both.floor = shifted.floor;
  for (const ViewGeometry* view : {&sagged, &shifted, &both}) {
    double worst_follow = 0.0, worst_built = 0.0;
    int compared = 0;
    for (double u = 20.0; u <= 188.0; u += 12.0) {
      for (double v = 90.0; v <= 155.0; v += 8.0) {
        const FloorPoint truth = calibration->to_floor({u, v}, *view);
        const FloorPoint a = follows->to_floor({u, v}, *view);
        const FloorPoint b = as_built->to_floor({u, v}, *view);
        if (!truth.ok() || truth.point_m.head<2>().norm() > 0.4) continue;
        ASSERT_TRUE(a.ok()) << a.reason;
        ASSERT_TRUE(b.ok()) << b.reason;
        // On the view's floor, as the truth is.
        EXPECT_NEAR(view->floor.normal.dot(a.point_m), view->floor.offset_m, 1e-9);
        worst_follow = std::max(worst_follow, (a.point_m - truth.point_m).norm());
        worst_built = std::max(worst_built, (b.point_m - truth.point_m).norm());
        ++compared;
      }
    }
    EXPECT_GT(compared, 50);
    EXPECT_LT(worst_follow, 5e-4);  // the table's own interpolation error (the first test's bound)
    EXPECT_GT(worst_built, 3e-3);   // the table's own view, not this one
  }
  fs::remove(file);
}

// follow_view places the table's camera from the robot description; a mapper configured without
// one says so (and how to do without).
TEST(LookupTable, FollowViewWithoutARobotDescriptionIsAClearError) {
  const fs::path file = temp_file("r.lut");
  synthetic_table(kHead).write(file);
  try {
    test::make_mapper("lookup_table", "{ tables: [" + file.string() + "] }", false);
    ADD_FAILURE() << "configured without a robot description";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("follow_view needs the robot description"),
              std::string::npos)
        << e.what();
  }
  fs::remove(file);
}

TEST(LookupTable, FileRoundTripsHeaderAndCells) {
  lookup_table::TableHeader h;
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
  lookup_table::LookupTable t(h);
  t.set(1, 2, 0.25f, -0.125f);
  t.set_none(2, 2, lookup_table::CellReason::above_horizon);
  const fs::path file = temp_file("rt.lut");
  t.write(file);
  EXPECT_EQ(fs::file_size(file) > 5 * 3 * 8, true);
  const lookup_table::LookupTable r = lookup_table::LookupTable::read(file);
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
      (void)lookup_table::LookupTable::read(file);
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
