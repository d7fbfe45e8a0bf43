// SPDX-License-Identifier: Apache-2.0
// The floor check (runtime/floor_check.hpp) on shapes whose answers are plain geometry: polygon
// measures against closed forms, the pixel-run outline against the pixels it outlines, each
// verdict of the rule through a mapper that sees the floor straight down at 1 mm per pixel, the
// scheduler keeping rejected detections apart, and the `mark:` section's load-time warning.
// The simulator's rendered marks, balls and boxes are in tests/simulator/floor_check_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pawprint/core/detector.hpp"
#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/runtime/floor_check.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/runtime/scheduler.hpp"

namespace pawprint {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The floor straight below at 1 mm per pixel: pixel (u, v) is floor (u, v) mm.
class FlatMapper final : public FloorMapper {
 public:
  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry&) const override {
    FloorPoint f;
    if (pixel.x() < 0.0) {  // a left edge, for outlines not all mapped
      f.status = MappingStatus::out_of_range;
      f.reason = "left of the test floor";
      return f;
    }
    f.point_m = {pixel.x() / 1000.0, pixel.y() / 1000.0, 0.0};
    return f;
  }

 protected:
  void on_configure(const ParamSet&) override {}
};

std::vector<Eigen::Vector3d> on_floor(const std::vector<Eigen::Vector2d>& xy) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : xy) out.emplace_back(p.x(), p.y(), 0.0);
  return out;
}

TEST(FloorPolygon, ASquareAtAnyYawAndOrientation) {
  for (const double yaw : {0.0, 0.3, 1.1}) {
    std::vector<Eigen::Vector2d> sq;
    for (int i = 0; i < 4; ++i) {
      const double a = yaw + kPi / 4 + i * kPi / 2;
      sq.emplace_back(0.5 + 0.02 * std::sqrt(2.0) * std::cos(a),
                      0.1 + 0.02 * std::sqrt(2.0) * std::sin(a));
    }
    for (const bool clockwise : {false, true}) {
      std::vector<Eigen::Vector2d> p = sq;
      if (clockwise) std::reverse(p.begin(), p.end());
      const FloorShapeMeasure m = measure_floor_polygon(on_floor(p), Eigen::Vector3d::UnitZ());
      EXPECT_NEAR(m.area_m2, 0.04 * 0.04, 1e-15);
      EXPECT_NEAR(m.elongation, 1.0, 1e-9);
      EXPECT_NEAR(m.corner_ratio, std::sqrt(0.5), 1e-9);
      EXPECT_NEAR((m.centre_m - Eigen::Vector3d(0.5, 0.1, 0.0)).norm(), 0.0, 1e-12);
    }
  }
}

TEST(FloorPolygon, ARectangleOnATiltedFloorHasItsSidesRatio) {
  // A 60 x 20 mm rectangle on a plane tilted 0.4 rad about x (a pitched body's floor).
  const Eigen::Vector3d n(0.0, -std::sin(0.4), std::cos(0.4));
  const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e2 = n.cross(e1);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.06, 0),
                        Eigen::Vector2d(0.06, 0.02), Eigen::Vector2d(0, 0.02)}) {
    pts.push_back(Eigen::Vector3d(0.1, 0.0, -0.1) + c.x() * e1 + c.y() * e2);
  }
  const FloorShapeMeasure m = measure_floor_polygon(pts, n);
  EXPECT_NEAR(m.area_m2, 0.06 * 0.02, 1e-15);
  EXPECT_NEAR(m.elongation, 3.0, 1e-9);  // second moments ∝ side²: sqrt of their ratio is 3
  EXPECT_NEAR(m.corner_ratio, std::hypot(0.03, 0.01) / std::sqrt(0.0012), 1e-9);
}

TEST(FloorPolygon, ADiscsCornerRatioIsOneOverRootPi) {
  std::vector<Eigen::Vector2d> disc;
  for (int i = 0; i < 720; ++i)
    disc.emplace_back(0.02 * std::cos(i * kPi / 360), 0.02 * std::sin(i * kPi / 360));
  const FloorShapeMeasure m = measure_floor_polygon(on_floor(disc), Eigen::Vector3d::UnitZ());
  // A regular 720-gon of circumradius r: area 360 r² sin(2π/720), corner ratio r / sqrt(area),
  // within 2e-5 of a disc's 1/sqrt(π).
  const double area = 360 * 0.02 * 0.02 * std::sin(kPi / 360);
  EXPECT_NEAR(m.area_m2, area, 1e-15);
  EXPECT_NEAR(m.elongation, 1.0, 1e-9);
  EXPECT_NEAR(m.corner_ratio, 0.02 / std::sqrt(area), 1e-9);
  EXPECT_NEAR(m.corner_ratio, 1.0 / std::sqrt(kPi), 2e-5);
}

TEST(RowRunOutline, OutlinesThePixelsItIsGiven) {
  // Rows 10..12: u 5..7, 4..7, 4..9. Its outline's area is the 3 + 4 + 6 pixels' 13.
  const auto outline = outline_of_row_runs(10, {5, 4, 4}, {7, 7, 9});
  const std::vector<Eigen::Vector2d> want{{4.5, 9.5},  {4.5, 10.5}, {3.5, 10.5}, {3.5, 12.5},
                                          {9.5, 12.5}, {9.5, 11.5}, {7.5, 11.5}, {7.5, 9.5}};
  ASSERT_EQ(outline.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(outline[i], want[i]) << i;
  EXPECT_NEAR(measure_floor_polygon(on_floor(outline), Eigen::Vector3d::UnitZ()).area_m2, 13.0,
              1e-12);
  EXPECT_TRUE(outline_of_row_runs(3, {}, {}).empty());
}

// A detection whose accepted pixels are those within the given per-row runs.
Detection region(int v0, const std::vector<int>& first, const std::vector<int>& last) {
  Detection d;
  d.outline_px = outline_of_row_runs(v0, first, last);
  double su = 0, sv = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    const int n = last[i] - first[i] + 1;
    d.pixel_count += n;
    su += 0.5 * (first[i] + last[i]) * n;
    sv += (v0 + static_cast<double>(i)) * n;
  }
  d.centre_px = {su / d.pixel_count, sv / d.pixel_count};
  return d;
}
Detection rectangle(int width, int height) {
  return region(100, std::vector<int>(height, 100), std::vector<int>(height, 100 + width - 1));
}
Detection disc(double radius_px) {
  std::vector<int> first, last;
  for (int v = -static_cast<int>(radius_px); v <= static_cast<int>(radius_px); ++v) {
    const double half = std::sqrt(radius_px * radius_px - v * v);
    first.push_back(200 - static_cast<int>(std::lround(half)));
    last.push_back(200 + static_cast<int>(std::lround(half)));
  }
  return region(200 - static_cast<int>(radius_px), first, last);
}

// A frame of one colour, large enough for every region of these tests.
Image plain_frame(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image frame = Image::make(320, 320, PixelFormat::rgb8);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      frame.row(v)[3 * u] = r;
      frame.row(v)[3 * u + 1] = g;
      frame.row(v)[3 * u + 2] = b;
    }
  }
  return frame;
}
const Image kRedFrame = plain_frame(217, 26, 26);  // the simulator's mark red: hue 0°

TEST(FloorCheck, EachVerdictOfTheRule) {
  const FlatMapper mapper;
  const ViewGeometry view;
  const MarkModel square;  // 40 mm, ±25 %, elongation 1.15 (+ 1 mm / 40 mm here: 1.179), red
  const auto check = [&](Detection d, const MarkModel& m, const Image& frame = kRedFrame) {
    check_on_floor(d, frame, mapper, view, m);
    return d.floor;
  };
  FloorCheck f = check(rectangle(40, 40), square);
  EXPECT_TRUE(f.checked && f.plausible && f.whole && f.from_outline) << f.why;
  EXPECT_NEAR(f.size_m, 0.040, 1e-12);
  EXPECT_NEAR((f.centre_m - Eigen::Vector3d(0.1195, 0.1195, 0.0)).norm(), 0.0, 1e-12);
  // Its colour: the 38 x 38 pixels off the rim, all of hue 0.
  EXPECT_TRUE(f.color_judged);
  EXPECT_EQ(f.colored_pixels, 38 * 38);
  EXPECT_NEAR(f.hue_deg, 0.0, 1e-12);

  // The colour class: red-orange (255, 77, 13) has hue 60 (77 - 13) / (255 - 13) = 15.9°, more
  // than 10° from red; with a 20° tolerance it is red enough; `any` has no colour test.
  f = check(rectangle(40, 40), square, plain_frame(255, 77, 13));
  EXPECT_FALSE(f.plausible);
  EXPECT_NEAR(f.hue_deg, 60.0 * 64.0 / 242.0, 1e-9);
  EXPECT_NE(f.why.find("its hue 16° is not red's (0° ± 10°)"), std::string::npos) << f.why;
  MarkModel tolerant = square;
  tolerant.hue_tolerance_deg = 20.0;
  EXPECT_TRUE(check(rectangle(40, 40), tolerant, plain_frame(255, 77, 13)).whole);
  // A magenta-ish red on the other side of 0°: (217, 26, 60) is at 360 - 60 * 34 / 191 = 349.3°.
  f = check(rectangle(40, 40), square, plain_frame(217, 26, 60));
  EXPECT_FALSE(f.plausible);
  EXPECT_NEAR(f.hue_deg, 360.0 - 60.0 * 34.0 / 191.0, 1e-9);
  MarkModel any_colour = square;
  any_colour.color = "any";
  f = check(rectangle(40, 40), any_colour, plain_frame(255, 77, 13));
  EXPECT_TRUE(f.whole && !f.color_judged) << f.why;
  // Grey has no hue: plausible by size and shape, but not the whole mark.
  f = check(rectangle(40, 40), square, plain_frame(120, 120, 120));
  EXPECT_TRUE(f.plausible && !f.whole && !f.color_judged);
  EXPECT_EQ(f.colored_pixels, 0);
  EXPECT_NE(f.why.find("its colour is not judged: 0 pixels"), std::string::npos) << f.why;

  f = check(rectangle(29, 29), square);  // 29 mm < 30 mm
  EXPECT_FALSE(f.plausible);
  EXPECT_NE(f.why.find("too small: its size on the floor 29.0 mm"), std::string::npos) << f.why;
  EXPECT_TRUE(check(rectangle(31, 31), square).whole);
  f = check(rectangle(51, 51), square);  // 51 mm > 50 mm
  EXPECT_FALSE(f.plausible);
  EXPECT_NE(f.why.find("too large"), std::string::npos) << f.why;

  // Elongation 46/34 = 1.35 > 1.179 (area 1564 mm², a 39.5 mm square's): a 3-D object's shadow.
  f = check(rectangle(46, 34), square);
  EXPECT_FALSE(f.plausible);
  EXPECT_NEAR(f.elongation, 46.0 / 34.0, 1e-9);
  EXPECT_NE(f.why.find("elongated 1.35 on the floor (at most 1.18 here"), std::string::npos)
      << f.why;
  EXPECT_TRUE(check(rectangle(42, 37), square).whole);  // 1.135

  // A 44 mm disc: round for a square model, whole for a disc model of its size.
  f = check(disc(22), square);
  EXPECT_FALSE(f.plausible);
  EXPECT_NE(f.why.find("round on the floor"), std::string::npos) << f.why;
  MarkModel round = square;
  round.shape = MarkShape::disc;
  round.size_m = 0.044;
  f = check(disc(22), round);
  EXPECT_TRUE(f.whole) << f.why;
  EXPECT_NEAR(f.size_m, 0.044, 0.001);
  f = check(rectangle(40, 40), round);
  EXPECT_FALSE(f.plausible);
  EXPECT_NE(f.why.find("cornered on the floor"), std::string::npos) << f.why;
  MarkModel any = square;
  any.shape = MarkShape::any;
  EXPECT_TRUE(check(disc(22), any).whole);  // area of a 39 mm square, round is fine

  // Partly hidden: a part is plausible, not whole; larger than the mark it is not.
  Detection part = rectangle(20, 40);
  part.partly_hidden = true;
  part.hidden_by = "robot: lf_paw";
  f = check(part, square);
  EXPECT_TRUE(f.plausible && !f.whole);
  EXPECT_NE(f.why.find("partly hidden (robot: lf_paw)"), std::string::npos) << f.why;
  Detection big = rectangle(60, 60);
  big.partly_hidden = true;
  big.hidden_by = "image edge";
  EXPECT_FALSE(check(big, square).plausible);

  // An outline the mapper cannot map whole: not judged, so not rejected.
  Detection edge = region(100, {-3, -3}, {30, 30});
  edge.centre_px = {13.5, 100.5};
  f = check(edge, square);
  EXPECT_TRUE(f.plausible && !f.whole);
  EXPECT_NE(f.why.find("not all mapped to the floor (out_of_range)"), std::string::npos) << f.why;

  // The same outline judged through a fallback mapper (the scheduler's camera model) where the
  // configured one does not map it.
  struct EverywhereMapper final : FloorMapper {
    FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry&) const override {
      FloorPoint p;
      p.point_m = {pixel.x() / 1000.0, pixel.y() / 1000.0, 0.0};
      return p;
    }
    void on_configure(const ParamSet&) override {}
  } everywhere;
  Detection edge_square = region(100, std::vector<int>(40, -5), std::vector<int>(40, 34));
  check_on_floor(edge_square, kRedFrame, mapper, view, square, &everywhere);
  EXPECT_TRUE(edge_square.floor.whole && edge_square.floor.by_camera_model)
      << edge_square.floor.why;
  EXPECT_NEAR(edge_square.floor.size_m, 0.040, 1e-12);

  // The fallback rule, without an outline: the size from the pixel count only.
  Detection counted = rectangle(46, 34);  // elongated, but only its 1564 mm² are judged
  counted.outline_px.clear();
  f = check(counted, square);
  EXPECT_TRUE(f.whole && !f.from_outline) << f.why;
  EXPECT_NEAR(f.area_m2, 46 * 34 * 1e-6, 1e-12);
  counted.pixel_count = 800;
  EXPECT_FALSE(check(counted, square).plausible);
}

// The camera model mapper is the pinhole model of the intrinsics: a floor point projected
// through the camera (project(), an independent formula) maps back to itself.
TEST(FloorCheck, TheCameraModelMapperInvertsThePinholeProjection) {
  PinholeIntrinsics k;
  k.width_px = 208;
  k.height_px = 160;
  k.fx_px = 192.0;
  k.fy_px = 191.0;
  k.cx_px = 103.5;
  k.cy_px = 79.5;
  const CameraModelMapper mapper(k);
  ViewGeometry view;
  view.camera.position_m = {0.1, 0.0, 0.05};
  // Looking forward and 50 degrees down: image right = -y, image down and optical axis in x-z.
  const double a = 50.0 * 3.14159265358979323846 / 180.0;
  view.camera.axes.col(0) = Eigen::Vector3d(0, -1, 0);
  view.camera.axes.col(1) = Eigen::Vector3d(-std::sin(a), 0, -std::cos(a));
  view.camera.axes.col(2) = Eigen::Vector3d(std::cos(a), 0, -std::sin(a));
  view.floor.offset_m = -0.12;  // z = -0.12
  for (const Eigen::Vector3d& truth :
       {Eigen::Vector3d(0.25, 0.03, -0.12), Eigen::Vector3d(0.18, -0.05, -0.12)}) {
    const auto px = project(k, view.camera.axes.transpose() * (truth - view.camera.position_m));
    ASSERT_TRUE(px);
    const FloorPoint f = mapper.to_floor(*px, view);
    ASSERT_TRUE(f.ok());
    EXPECT_LT((f.point_m - truth).norm(), 1e-12);
  }
  EXPECT_FALSE(mapper.to_floor({103.5, -400.0}, view).ok());  // above the horizon
}

// The scheduler holds every detection to the mark model: with test_red (no outline: the fallback
// rule) and the synthetic 12 x 12 px mark, a 12 mm model keeps it and a 40 mm one rejects it.
TEST(FloorCheck, TheSchedulerKeepsRejectedDetectionsApart) {
  for (const double size_m : {0.012, 0.04}) {
    const std::string config =
        "backend: { plugin: test_backend }\n"
        "mark: { size_m: " +
        std::to_string(size_m) +
        " }\n"
        "pipeline:\n"
        "  detection: { plugin: test_red }\n"
        "  mapping: { plugin: test_flat_mapper }\n"
        "behavior: { plugin: test_script, params: { succeed_after_ticks: 3 } }\n";
    SimClock clock;
    auto p = load_pipeline_text(config, "mark.yaml", clock);
    ASSERT_EQ(p->warnings().size(), 1u);
    EXPECT_NE(p->warnings()[0].message.find("reports no outline"), std::string::npos);
    EXPECT_EQ(p->warnings()[0].line, 2);
    int seen = 0;
    std::vector<std::size_t> detected;
    boost::signals2::scoped_connection a =
        p->events().mark_seen.connect([&](const Detection&) { ++seen; });
    boost::signals2::scoped_connection b = p->events().marks_detected.connect(
        [&](const std::vector<Detection>& d, const CameraFrame&) { detected.push_back(d.size()); });
    Scheduler s(*p, clock);
    s.set_view_geometry([](const SensorSnapshot&, const CameraFrame&) {
      return std::optional<ViewGeometry>(ViewGeometry{});
    });
    s.tick();
    const Perception& seen_now = s.last_perception();
    if (size_m < 0.02) {
      ASSERT_EQ(seen_now.detections.size(), 1u);
      EXPECT_TRUE(seen_now.detections[0].floor.whole);
      EXPECT_NEAR(seen_now.detections[0].floor.size_m, 0.012, 1e-9);
      EXPECT_TRUE(seen_now.rejected.empty());
      ASSERT_TRUE(seen_now.target.has_value());
      EXPECT_EQ(seen, 1);
      EXPECT_EQ(detected, std::vector<std::size_t>{1});
    } else {
      EXPECT_TRUE(seen_now.detections.empty());
      ASSERT_EQ(seen_now.rejected.size(), 1u);
      EXPECT_NE(seen_now.rejected[0].floor.why.find("too small"), std::string::npos);
      EXPECT_FALSE(seen_now.target.has_value());
      EXPECT_EQ(seen, 0);
      EXPECT_EQ(detected, std::vector<std::size_t>{0});
    }
  }
}

TEST(FloorCheck, WithoutAMarkSectionNothingIsChecked) {
  SimClock clock;
  auto p = load_pipeline_text(
      "backend: { plugin: test_backend }\n"
      "pipeline:\n"
      "  detection: { plugin: test_red }\n"
      "  mapping: { plugin: test_flat_mapper }\n"
      "behavior: { plugin: test_script, params: { succeed_after_ticks: 3 } }\n",
      "no_mark.yaml", clock);
  EXPECT_EQ(p->mark_model(), nullptr);
  EXPECT_TRUE(p->warnings().empty());
  Scheduler s(*p, clock);
  s.set_view_geometry([](const SensorSnapshot&, const CameraFrame&) {
    return std::optional<ViewGeometry>(ViewGeometry{});
  });
  s.tick();
  ASSERT_EQ(s.last_perception().detections.size(), 1u);
  EXPECT_FALSE(s.last_perception().detections[0].floor.checked);
}

}  // namespace
}  // namespace pawprint
