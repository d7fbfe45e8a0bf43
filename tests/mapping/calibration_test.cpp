// SPDX-License-Identifier: Apache-2.0
// The calibration mapper against independent expectations: points on the floor projected into the
// image with the pinhole model written out here must map back to themselves, and at the zero head
// pose the floor distance follows from the camera height of docs/background.md §4 by trigonometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mapping_test_support.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/runtime/pipeline.hpp"

namespace pawprint {
namespace {

using test::project;
using test::robot;

std::unique_ptr<FloorMapper> make_mapper(const std::string& params_yaml = "{}") {
  return test::make_mapper("calibration", params_yaml);
}

TEST(CalibrationMapper, ZeroHeadPoseMatchesTrigonometryFromTheFacts) {
  auto mapper = make_mapper("{ max_range_m: 5.0 }");
  const PinholeIntrinsics& k = robot()->camera().intrinsics();
  ViewGeometry view;
  view.camera = robot()->camera_pose(HeadAngles{});
  const double h = 0.15;  // floor 15 cm below the body origin, body level
  view.floor.normal = Eigen::Vector3d::UnitZ();
  view.floor.offset_m = -h;
  for (double v : {100.0, 130.0, 159.0}) {
    const FloorPoint f = mapper->to_floor({k.cx_px, v}, view);
    ASSERT_TRUE(f.ok()) << f.reason;
    // docs/background.md §4: camera at (148.56, 0, 84.90) mm looking along +x at the zero pose.
    const double depression = std::atan((v - k.cy_px) / k.fy_px);
    const double expected_x = 0.14856 + (0.08490 + h) / std::tan(depression);
    EXPECT_NEAR(f.point_m.x(), expected_x, 2e-5) << "v=" << v;
    EXPECT_NEAR(f.point_m.y(), 0.0, 1e-9);
    EXPECT_NEAR(f.point_m.z(), -h, 1e-12);
  }
  // The centre row looks at the horizon; the upper half at the sky.
  EXPECT_EQ(mapper->to_floor({k.cx_px, k.cy_px}, view).status, MappingStatus::above_horizon);
  EXPECT_EQ(mapper->to_floor({10.0, 20.0}, view).status, MappingStatus::above_horizon);
  EXPECT_EQ(mapper->to_floor({-3.0, 150.0}, view).status, MappingStatus::outside_image);
  // 3.1° below the horizon the floor is 4.3 m away: beyond the default 1 m range.
  EXPECT_EQ(make_mapper()->to_floor({k.cx_px, 90.0}, view).status, MappingStatus::out_of_range);
}

// Random head poses within the limits, the robot in its standing posture: every floor point
// that the camera sees maps back to itself.
TEST(CalibrationMapper, FollowsAnyHeadPose) {
  auto mapper = make_mapper("{ max_range_m: 5.0 }");
  const PinholeIntrinsics& k = robot()->camera().intrinsics();
  std::mt19937 rng(7);
  const JointVector stand = robot()->default_posture();
  int checked = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    HeadAngles head;
    auto draw = [&](JointId j) {
      const auto& l = robot()->limits(j);
      return std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
    };
    head.tilt_rad = draw(JointId::head_tilt);
    head.pan_rad = draw(JointId::head_pan);
    head.nod_rad = draw(JointId::head_nod);
    const ViewGeometry view = view_geometry(*robot(), stand, head);
    const FloorFrame floor = floor_frame(view.floor);
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector2d xy(std::uniform_real_distribution<double>(-0.2, 1.0)(rng),
                               std::uniform_real_distribution<double>(-0.6, 0.6)(rng));
      const Eigen::Vector3d point = floor.origin + xy.x() * floor.e1 + xy.y() * floor.e2;
      const auto px = project(view, k, point);
      if (!px) continue;
      const FloorPoint f = mapper->to_floor(*px, view);
      if (f.status == MappingStatus::above_horizon) continue;  // grazing rays within 0.5°
      ASSERT_TRUE(f.ok()) << f.reason;
      worst = std::max(worst, (f.point_m - point).norm());
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_LT(worst, 1e-9);
}

TEST(CalibrationMapper, ExplicitIntrinsicsAndDistortionRoundTrip) {
  // Barrel distortion: distort an ideal point with the model, then the mapper must undo it.
  auto mapper = make_mapper(
      "{ intrinsics: params, fx_px: 200, fy_px: 200, cx_px: 103.5, cy_px: 79.5, k1: -0.08, k2: "
      "0.01 }");
  ViewGeometry view;
  view.camera = robot()->camera_pose(HeadAngles{-0.6, 0.2, 0.0});
  view.floor.offset_m = -0.14;
  // The floor point seen along the ideal (undistorted) direction (x, y, 1) of the camera.
  const double x = 0.12, y = 0.2, r2 = x * x + y * y;
  const Eigen::Vector3d dir = view.camera.axes * Eigen::Vector3d(x, y, 1.0);
  ASSERT_LT(dir.z(), 0.0);
  const Eigen::Vector3d point =
      view.camera.position_m + (-0.14 - view.camera.position_m.z()) / dir.z() * dir;
  const double scale = 1.0 - 0.08 * r2 + 0.01 * r2 * r2;
  const Eigen::Vector2d px(103.5 + 200 * x * scale, 79.5 + 200 * y * scale);
  const FloorPoint f = mapper->to_floor(px, view);
  ASSERT_TRUE(f.ok()) << f.reason;
  EXPECT_LT((f.point_m - point).norm(), 1e-7);
}

TEST(CalibrationMapper, NeedsARobotDescriptionForItsDefaultIntrinsics) {
  auto mapper = Registry::instance().create<FloorMapper>("calibration");
  const PluginInfo* info = Registry::instance().find("mapping", "calibration");
  EXPECT_THROW(mapper->configure(default_params(info->schema()), PluginContext{}), PluginError);
}

TEST(CalibrationMapper, LoadsFromAConfigWithTheRobotDescription) {
  SimClock clock;
  auto p = load_pipeline_text(
      "robot: { description: " + std::string(PAWPRINT_SOURCE_DIR) +
          "/configs/robots/ers7.yaml }\npipeline: { mapping: { plugin: calibration } }\n",
      "m.yaml", clock);
  ASSERT_NE(p->mapper(), nullptr);
  ASSERT_NE(p->robot(), nullptr);
}

}  // namespace
}  // namespace pawprint
