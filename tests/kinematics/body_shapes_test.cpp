// SPDX-License-Identifier: Apache-2.0
// The description's link shapes (body_shapes.hpp): posed shapes against forward kinematics, ray
// hits against analytic answers, the silhouette against a brute-force ray cast, and the
// loader's checks of `shapes:`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include <Eigen/Geometry>

#include "kin_test_support.hpp"
#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"

namespace pawprint {
namespace {

const PosedShape& by_name(const std::vector<PosedShape>& shapes, const std::string& name) {
  for (const PosedShape& s : shapes)
    if (s.shape->name == name) return s;
  throw std::out_of_range("no shape " + name);
}

JointVector random_joints(const RobotModel& model, std::mt19937& rng) {
  JointVector q = model.default_posture();
  for (const Leg leg : kAllLegs) set_leg_angles(q, leg, test::random_leg_angles(model, leg, rng));
  return q;
}

TEST(BodyShapes, ShippedDescriptionHasEveryLinkShape) {
  const auto model = test::ers7();
  EXPECT_TRUE(missing_link_shapes(model->description()).empty());
  EXPECT_EQ(model->description().shapes.size(), 19u);
}

TEST(BodyShapes, PosedLegShapesFollowForwardKinematics) {
  const auto model = test::ers7();
  std::mt19937 rng(14);
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = random_joints(*model, rng);
    const HeadAngles head = test::random_head(*model, rng);
    const std::vector<PosedShape> posed = pose_shapes(*model, q, head);
    for (const Leg leg : kAllLegs) {
      std::string prefix(leg_name(leg));
      std::transform(prefix.begin(), prefix.end(), prefix.begin(), ::tolower);
      const LegPoints fk = model->leg_points(leg, leg_angles(q, leg));
      const PosedShape& paw = by_name(posed, prefix + "_paw");
      EXPECT_LT((paw.a_m - fk.ball_centre_m).norm(), 1e-12) << prefix << " trial " << trial;
      EXPECT_DOUBLE_EQ(paw.radius_m, model->ball_radius_m());
      const PosedShape& shank = by_name(posed, prefix + "_shank");
      EXPECT_LT((shank.a_m - fk.knee_m).norm(), 1e-12);
      EXPECT_LT((shank.b_m - fk.ball_centre_m).norm(), 1e-12);
      const PosedShape& thigh = by_name(posed, prefix + "_thigh");
      EXPECT_LT((thigh.b_m - fk.knee_m).norm(), 1e-12);
    }
    // The head box moves with the camera: its centre keeps its offset in the camera frame.
    const CameraPose cam0 = model->camera_pose(HeadAngles{});
    const CameraPose cam = model->camera_pose(head);
    const std::vector<PosedShape> posed0 = pose_shapes(*model, q, HeadAngles{});  // outlives h0
    const PosedShape& h0 = by_name(posed0, "head");
    const PosedShape& h = by_name(posed, "head");
    EXPECT_LT((cam.axes.transpose() * (h.a_m - cam.position_m) -
               cam0.axes.transpose() * (h0.a_m - cam0.position_m))
                  .norm(),
              1e-12);
    EXPECT_LT((h.axes - cam.axes * cam0.axes.transpose()).norm(), 1e-12);
    // The trunk does not move.
    EXPECT_EQ(by_name(posed, "trunk").a_m, model->description().shapes[0].a_m);
  }
}

// One posed shape, built directly.
PosedShape sphere(const Eigen::Vector3d& c, double r) {
  PosedShape s;
  s.kind = ShapeKind::sphere;
  s.a_m = c;
  s.radius_m = r;
  return s;
}
PosedShape capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
  PosedShape s;
  s.kind = ShapeKind::capsule;
  s.a_m = a;
  s.b_m = b;
  s.radius_m = r;
  return s;
}
PosedShape box(const Eigen::Vector3d& c, const Eigen::Vector3d& half, const Eigen::Matrix3d& axes) {
  PosedShape s;
  s.kind = ShapeKind::box;
  s.a_m = c;
  s.half_size_m = half;
  s.axes = axes;
  return s;
}

TEST(BodyShapes, RaySphereMatchesTheChordGeometry) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  for (const double b : {0.0, 0.01, 0.029}) {
    // Centre 1 m ahead, b off the ray: the ray enters at 1 − √(r² − b²).
    const auto hit = first_hit({sphere({1.0, b, 0.0}, 0.03)}, o, x, 10.0);
    ASSERT_TRUE(hit) << b;
    EXPECT_NEAR(*hit, 1.0 - std::sqrt(0.03 * 0.03 - b * b), 1e-12);
  }
  EXPECT_FALSE(first_hit({sphere({1.0, 0.031, 0.0}, 0.03)}, o, x, 10.0));
  EXPECT_FALSE(first_hit({sphere({-1.0, 0.0, 0.0}, 0.03)}, o, x, 10.0)) << "behind";
  EXPECT_FALSE(first_hit({sphere({1.0, 0.0, 0.0}, 0.03)}, o, x, 0.9)) << "beyond max";
  EXPECT_FALSE(first_hit({sphere({0.01, 0.0, 0.0}, 0.03)}, o, x, 10.0)) << "contains the origin";
  // The nearer of two.
  const auto two = first_hit_shape({sphere({2.0, 0, 0}, 0.1), sphere({1.0, 0, 0}, 0.1)}, o, x, 9);
  ASSERT_TRUE(two);
  EXPECT_NEAR(two->distance_m, 0.9, 1e-12);
}

TEST(BodyShapes, RayCapsuleHitsTheSideOrAnEndCap) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const std::vector<PosedShape> c = {capsule({1.0, 0.0, -0.1}, {1.0, 0.0, 0.1}, 0.05)};
  // Beside the cylinder: the side is 0.05 before the axis.
  auto hit = first_hit(c, {0.0, 0.0, 0.05}, x, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 0.95, 1e-12);
  // Above the top end: the cap sphere, 0.02 above its centre.
  hit = first_hit(c, {0.0, 0.0, 0.12}, x, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 1.0 - std::sqrt(0.05 * 0.05 - 0.02 * 0.02), 1e-12);
  EXPECT_FALSE(first_hit(c, {0.0, 0.0, 0.1501}, x, 10.0));
  // Along the axis from below: the bottom cap, 0.05 below the end point.
  hit = first_hit(c, {1.0, 0.0, -1.0}, Eigen::Vector3d::UnitZ(), 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 1.0 - 0.1 - 0.05, 1e-12);
  // A slanted ray meeting the side: the cylinder of radius r about the z axis through (1, 0).
  const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.0, 0.02).normalized();
  hit = first_hit(c, {0.0, 0.0, 0.0}, d, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit * d.x(), 0.95, 1e-12);
  EXPECT_FALSE(first_hit(c, {1.0, 0.0, 0.0}, x, 10.0)) << "contains the origin";
}

TEST(BodyShapes, RayBoxSlabs) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d half(0.1, 0.1, 0.1);
  auto hit =
      first_hit({box({1.0, 0.0, 0.0}, half, Eigen::Matrix3d::Identity())}, {0, 0.05, 0}, x, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 0.9, 1e-12);
  EXPECT_FALSE(
      first_hit({box({1.0, 0.0, 0.0}, half, Eigen::Matrix3d::Identity())}, {0, 0.11, 0}, x, 10.0));
  // Turned 45° about z: the ray along x meets the vertical edge at 1 − 0.1·√2; off the axis by y
  // it meets a face at 1 − 0.1·√2 + |y|.
  const Eigen::Matrix3d turned =
      Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  hit = first_hit({box({1.0, 0.0, 0.0}, half, turned)}, Eigen::Vector3d::Zero(), x, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 1.0 - 0.1 * std::sqrt(2.0), 1e-12);
  hit = first_hit({box({1.0, 0.0, 0.0}, half, turned)}, {0, 0.03, 0}, x, 10.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 1.0 - 0.1 * std::sqrt(2.0) + 0.03, 1e-12);
  EXPECT_FALSE(first_hit({box({0.05, 0.0, 0.0}, half, turned)}, Eigen::Vector3d::Zero(), x, 10.0))
      << "contains the origin";
}

TEST(BodyShapes, SegmentBlockedStopsShortOfTheEnd) {
  const std::vector<PosedShape> ball = {sphere({0.5, 0.0, 0.0}, 0.1)};
  EXPECT_TRUE(segment_blocked(ball, {0, 0, 0}, {1, 0, 0}));
  EXPECT_FALSE(segment_blocked(ball, {0, 0, 0}, {0, 1, 0}));
  // A point the ball touches (the segment ends on its surface) is not hidden.
  EXPECT_FALSE(segment_blocked(ball, {0, 0, 0}, {0.4, 0, 0}));
  EXPECT_TRUE(segment_blocked(ball, {0, 0, 0}, {0.45, 0, 0}));
}

// Every pixel by first_hit over all shapes, with no culling: the reference for the silhouette.
Silhouette brute_force(const RobotModel& model, const JointVector& q, const HeadAngles& head,
                       const PinholeIntrinsics& k) {
  const std::vector<PosedShape> posed = pose_shapes(model, q, head);
  const CameraPose cam = model.camera_pose(head);
  Silhouette s;
  s.width_px = k.width_px;
  s.height_px = k.height_px;
  s.mask.assign(static_cast<std::size_t>(k.width_px * k.height_px), 0);
  for (int v = 0; v < k.height_px; ++v)
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector3d d = cam.axes * pixel_ray(k, Eigen::Vector2d(u, v));
      if (first_hit(posed, cam.position_m, d, 100.0))
        s.mask[static_cast<std::size_t>(v * k.width_px + u)] = 1;
    }
  return s;
}

TEST(BodyShapes, SilhouetteEqualsABruteForceRayCast) {
  const auto model = test::ers7();
  const PinholeIntrinsics& k = model->camera().intrinsics();
  std::mt19937 rng(7);
  int with_robot = 0;
  for (int trial = 0; trial < 12; ++trial) {
    JointVector q = trial == 0 ? model->posture("reach_crouch") : random_joints(*model, rng);
    const HeadAngles head =
        trial == 0 ? HeadAngles{-1.30, 0.33, -0.2} : test::random_head(*model, rng);
    const Silhouette fast = robot_silhouette(*model, q, head, k, k.width_px, k.height_px);
    const Silhouette slow = brute_force(*model, q, head, k);
    EXPECT_EQ(fast.mask, slow.mask) << "trial " << trial;
    with_robot += fast.empty() ? 0 : 1;
    // Restricted to a region: the same pixels inside it, none outside.
    const std::vector<PixelRect> region = {PixelRect{40, 30, 120, 100}};
    const Silhouette part =
        shapes_silhouette(pose_shapes(*model, q, head), model->camera_pose(head), k, k.width_px,
                          k.height_px, &region);
    for (int v = 0; v < k.height_px; ++v)
      for (int u = 0; u < k.width_px; ++u) {
        const bool inside = u >= 40 && u <= 120 && v >= 30 && v <= 100;
        ASSERT_EQ(part.at(u, v), inside && fast.at(u, v)) << u << "," << v;
      }
  }
  EXPECT_GT(with_robot, 0) << "no pose showed any part of the robot";
  const Silhouette crouch =
      robot_silhouette(*model, model->posture("reach_crouch"), HeadAngles{-1.30, 0.33, -0.2}, k,
                       k.width_px, k.height_px);
  EXPECT_FALSE(crouch.empty()) << "the left front paw is in view";
}

// --- the loader ------------------------------------------------------------------------------

std::string shipped_text() {
  std::ifstream in(test::ers7_path());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p == std::string::npos) return text;
  return text.replace(p, from.size(), to);
}

bool has_error(const Diagnostics& d, const std::string& text, int line) {
  for (const auto& item : d.items()) {
    if (item.to_string().find(text) != std::string::npos && (line == 0 || item.line == line))
      return true;
  }
  return false;
}

int line_of(const std::string& text, const std::string& needle) {
  const std::size_t p = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n'));
}

TEST(BodyShapes, LoaderReportsBadShapesWithPosition) {
  std::string text = shipped_text();
  text = replace(text, "{name: lf_shoulder, link: lf_j1, kind: sphere",
                 "{name: lf_shoulder, link: lf_j1, kind: cone");
  text = replace(text, "{name: rf_thigh, link: rf_j2", "{name: rf_thigh, link: rf_j9");
  text = replace(text,
                 "{name: lh_paw, link: lh_j3, kind: sphere, centre_mm: [-60.47055260881026, "
                 "67.2, -135.7802433783177], radius_mm: 11.7165",
                 "{name: lh_paw, link: lh_j3, kind: sphere, centre_mm: [-60.47055260881026, "
                 "67.2, -135.7802433783177], radius_mm: -2");
  text = replace(text, "{name: rh_hip,", "{name: rh_thigh,");
  text = replace(text, "half_size_mm: [97.5, 50, 34.375]", "half_size_mm: [97.5, 0, 34.375]");
  text = replace(text, "{name: neck, link: head_pan, kind: capsule,",
                 "{name: neck, link: head_pan, kind: capsule, centre_mm: [0, 0, 0],");
  Diagnostics d;
  EXPECT_EQ(load_robot_model_text(text, "bad.yaml", d), nullptr);
  const std::string all = d.to_string();
  EXPECT_TRUE(
      has_error(d, "expected one of sphere, capsule, box, got 'cone'", line_of(text, "kind: cone")))
      << all;
  EXPECT_TRUE(has_error(d, "unknown link 'rf_j9'; expected trunk or a leg or head joint",
                        line_of(text, "rf_j9")))
      << all;
  EXPECT_TRUE(has_error(d, "expected a number > 0, got -2", line_of(text, "radius_mm: -2"))) << all;
  EXPECT_TRUE(has_error(d, "duplicate shape name 'rh_thigh' (first given at bad.yaml:",
                        line_of(text, "{name: rh_thigh, link: rh_j2")))
      << all;
  EXPECT_TRUE(has_error(d, "expected three half sizes > 0", line_of(text, "[97.5, 0, 34.375]")))
      << all;
  EXPECT_TRUE(has_error(d, "a capsule takes from_mm, to_mm, radius_mm, not centre_mm",
                        line_of(text, "{name: neck, link:")))
      << all;
  EXPECT_TRUE(has_error(d, "bad.yaml:", 0));
}

TEST(BodyShapes, DescriptionWithoutShapesLoadsAndSaysWhatIsMissing) {
  std::string text = shipped_text();
  const std::size_t from = text.find("\nshapes:");
  const std::size_t to = text.find("\npostures:");
  ASSERT_NE(from, std::string::npos);
  text.erase(from, to - from);
  Diagnostics d;
  const auto model = load_robot_model_text(text, "no_shapes.yaml", d);
  ASSERT_NE(model, nullptr) << d.to_string();
  EXPECT_TRUE(model->description().shapes.empty());
  const std::vector<std::string> missing = missing_link_shapes(model->description());
  EXPECT_EQ(missing.size(), 15u);
  EXPECT_EQ(missing.front(), "trunk");
  EXPECT_NE(std::find(missing.begin(), missing.end(), "lf_paw"), missing.end());
  EXPECT_TRUE(robot_silhouette(*model, model->default_posture(), HeadAngles{},
                               model->camera().intrinsics(), 208, 160)
                  .empty());
}

}  // namespace
}  // namespace pawprint
