// SPDX-License-Identifier: Apache-2.0
// Head chain → camera pose against docs/background.md §4, and the pinhole intrinsics.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "kin_test_support.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"

namespace pawprint {
namespace {

using test::ers7;
using test::kDeg;
using test::kMm;
using test::mm;

TEST(CameraPose, ZeroPoseLooksForwardFromFacts) {
  const CameraPose c = ers7()->camera_pose(HeadAngles{});
  EXPECT_LT((c.position_m - mm(148.56, 0, 84.90)).norm(), 0.006 * kMm) << c.position_m.transpose();
  EXPECT_LT((c.axes.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);  // optical axis +x
  EXPECT_LT((c.axes.col(0) + Eigen::Vector3d::UnitY()).norm(), 1e-12);  // image right = −y
  EXPECT_LT((c.axes.col(1) + Eigen::Vector3d::UnitZ()).norm(), 1e-12);  // image down = −z
}

TEST(CameraPose, WebotsDefaultPostureFromFacts) {
  const auto m = ers7();
  const CameraPose c = m->camera_pose(head_angles(m->posture("webots_default")));
  EXPECT_LT((c.position_m - mm(188.56, 0, 74.18)).norm(), 0.006 * kMm) << c.position_m.transpose();
  EXPECT_LT((c.axes.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);  // level again
}

TEST(CameraPose, SignConventionsAndOrthonormalAxes) {
  const auto m = ers7();
  const double d = 0.2;
  EXPECT_GT(m->camera_pose({d, 0, 0}).axes.col(2).z(), 0.0);  // tilt + looks up
  EXPECT_GT(m->camera_pose({0, d, 0}).axes.col(2).y(), 0.0);  // pan + looks left
  EXPECT_GT(m->camera_pose({0, 0, d}).axes.col(2).z(), 0.0);  // nod + looks up
  std::mt19937 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Matrix3d a = m->camera_pose(test::random_head(*m, rng)).axes;
    ASSERT_LT((a.transpose() * a - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    ASSERT_NEAR(a.determinant(), 1.0, 1e-12);
    ASSERT_LT((a.col(0).cross(a.col(1)) - a.col(2)).norm(), 1e-12);  // right × down = optical
  }
  // Pan turns about the axis through the tilt point, so at zero tilt the camera height stays.
  EXPECT_NEAR(m->camera_pose({0, 0.7, 0}).position_m.z(), 84.90 * kMm, 0.006 * kMm);
}

TEST(CameraIntrinsics, FromFieldOfViewAndCalibration) {
  const CameraSpec& cam = ers7()->camera();
  EXPECT_EQ(cam.width_px, 208);
  EXPECT_EQ(cam.height_px, 160);
  EXPECT_NEAR(cam.horizontal_fov_rad, 56.9 * kDeg, 1e-12);
  const PinholeIntrinsics& k = cam.intrinsics();
  EXPECT_FALSE(cam.use_calibrated);
  EXPECT_NEAR(k.fx_px, 191.9, 0.05);  // docs/background.md §4: 104 / tan(28.45°)
  EXPECT_NEAR(k.fy_px, 80.0 / std::tan(22.6 * kDeg), 1e-9);
  EXPECT_DOUBLE_EQ(k.cx_px, 103.5);  // (208 − 1) / 2: pixel centres at integers
  EXPECT_DOUBLE_EQ(k.cy_px, 79.5);
  ASSERT_TRUE(cam.calibrated.has_value());
  EXPECT_DOUBLE_EQ(cam.calibrated->fx_px, 198.807);
  EXPECT_DOUBLE_EQ(cam.calibrated->cy_px, 85.0399);
  EXPECT_DOUBLE_EQ(cam.calibrated->distortion[1], 0.38485);
  // The image edges (outer pixel boundaries, half a pixel beyond the outer centres) are the half
  // fields of view.
  const Eigen::Vector3d edge = pixel_ray(k, {207.5, 79.5});
  EXPECT_NEAR(std::atan2(edge.x(), edge.z()), 28.45 * kDeg, 1e-12);
  const Eigen::Vector3d top = pixel_ray(k, {103.5, -0.5});
  EXPECT_NEAR(std::atan2(-top.y(), top.z()), 22.6 * kDeg, 1e-12);
  const Eigen::Vector3d p(0.03, -0.02, 0.4);
  const auto uv = project(k, p);
  ASSERT_TRUE(uv.has_value());
  EXPECT_LT((pixel_ray(k, *uv) - p.normalized()).norm(), 1e-12);
  EXPECT_FALSE(project(k, Eigen::Vector3d(0, 0, -1)).has_value());
}

}  // namespace
}  // namespace pawprint
