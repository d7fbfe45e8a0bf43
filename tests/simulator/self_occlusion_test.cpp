// SPDX-License-Identifier: Apache-2.0
// The robot's own silhouette (kinematics body_shapes.hpp) against the simulator's rendered head
// view, and the self-occlusion helper (runtime/self_occlusion.hpp) on rendered frames: a mark
// partly under the left front paw is partly hidden by it, a mark in the open is not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

#include <mujoco/mjdata.h>
#include <mujoco/mjmodel.h>

#include "configured_plugin.hpp"
#include "pawprint/core/detector.hpp"
#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/runtime/self_occlusion.hpp"
#include "pawprint/sim/simulator.hpp"
#include "robot_fixture.hpp"

namespace pawprint::sim {
namespace {

const HeadAngles kLocateHead{-1.30, 0.33, -0.2};  // the locate pose of behaviors/reach_mark.yaml

SimOptions physics_only() {
  SimOptions o;
  o.camera_rate_hz = 0.0;
  return o;
}

// From the default stand smoothly into reach_crouch with the head at the locate pose (the feet
// stay where they stood), then still.
void crouch(Simulator& sim) {
  const JointVector stand = test::ers7()->default_posture();
  JointVector goal = test::ers7()->posture("reach_crouch");
  set_head_angles(goal, kLocateHead);
  for (int i = 1; i <= 75; ++i) {
    JointCommand c;
    for (std::size_t j = 0; j < kJointCount; ++j)
      c.target_rad[j] = stand[j] + (goal[j] - stand[j]) * i / 75.0;
    sim.command(c);
    sim.advance_to(i * 0.032);
  }
  sim.advance_to(3.0);
}

// A plain green floor: every unsaturated pixel of the head view is the robot (grey shell or dark
// joints); the floor, lit or in shadow, stays green.
bool robot_pixel(const std::uint8_t* p) { return p[1] < 1.3 * std::max(p[0], p[2]) + 5; }

World green_floor() {
  World w = default_world();
  w.marks.clear();
  w.distractors.clear();
  w.floor.kind = FloorKind::plain;
  w.floor.colour = {0.15, 0.55, 0.15};
  return w;
}

// The simulator's robot geoms are the description's shapes: each geom named after a shape sits
// where pose_shapes puts it (body frame, from MuJoCo's own forward kinematics) with its size.
TEST(SelfOcclusion, RobotGeomsAreTheDescriptionsPosedShapes) {
  const auto model = test::ers7();
  Simulator sim(model, green_floor(), physics_only());
  const mjModel_* m = sim.mj_model();
  const mjData_* d = sim.mj_data();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const JointLimits& l = model->limits(static_cast<JointId>(i));
      q[i] = l.min_rad + unit(rng) * (l.max_rad - l.min_rad);
    }
    Pose body;
    body.position_m = {0.1, -0.2, 0.5};
    body.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    sim.set_state(body, q);
    const std::vector<PosedShape> posed = pose_shapes(*model, q, head_angles(q));
    int found = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      const std::string name(m->names + m->name_geomadr[g]);
      const auto it = std::find_if(posed.begin(), posed.end(),
                                   [&](const PosedShape& p) { return p.shape->name == name; });
      if (it == posed.end()) continue;
      ++found;
      const Eigen::Vector3d centre_w(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                     d->geom_xpos[3 * g + 2]);
      const Eigen::Vector3d centre_b = body.rotation.transpose() * (centre_w - body.position_m);
      const Eigen::Vector3d expected =
          it->kind == ShapeKind::capsule ? Eigen::Vector3d(0.5 * (it->a_m + it->b_m)) : it->a_m;
      worst = std::max(worst, (centre_b - expected).norm());
      if (it->kind == ShapeKind::box) {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(m->geom_size[3 * g + i], it->half_size_m[i], 1e-12);
      } else {
        EXPECT_NEAR(m->geom_size[3 * g], it->radius_m, 1e-12) << name;
      }
      if (it->kind == ShapeKind::capsule) {
        EXPECT_NEAR(2.0 * m->geom_size[3 * g + 1], (it->b_m - it->a_m).norm(), 1e-9) << name;
      }
    }
    EXPECT_EQ(found, static_cast<int>(model->description().shapes.size()));
  }
  EXPECT_LT(worst, 1e-6);
  RecordProperty("worst_centre_error_m", std::to_string(worst));
}

TEST(SelfOcclusion, SilhouetteMatchesTheRenderedHeadView) {
  const auto model = test::ers7();
  Simulator sim(model, green_floor(), physics_only());
  crouch(sim);
  const Image img = sim.render_head();
  const JointVector q = sim.measured_joints();
  const PinholeIntrinsics& k = model->camera().intrinsics();
  const Silhouette s = robot_silhouette(*model, q, head_angles(q), k, img.width, img.height);
  long both = 0, either = 0, rendered = 0, predicted = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const bool r = robot_pixel(img.row(v) + 3 * u);
      const bool p = s.at(u, v);
      both += r && p;
      either += r || p;
      rendered += r;
      predicted += p;
    }
  ASSERT_GT(rendered, 500) << "the left front leg should be in view";
  const double iou = static_cast<double>(both) / static_cast<double>(either);
  RecordProperty("silhouette_iou", std::to_string(iou));
  std::printf("[ silhouette ] rendered %ld px, predicted %ld px, IoU %.3f\n", rendered, predicted,
              iou);
  EXPECT_GE(iou, 0.9);
}

// The mark in a frame rendered after the crouch, detected by color_mask with its accepted mask,
// then classified by the scheduler's helper from the measured joints and the frame's head angles.
// `place` may move the mark after the crouch (given the simulator).
std::vector<Detection> detect_after_crouch(const Eigen::Vector2d& mark_m, double yaw_rad,
                                           double size_m,
                                           const std::function<void(Simulator&)>& place = nullptr,
                                           const std::string& detector_name = "color_mask") {
  World world = green_floor();
  world.floor.colour = {0.5, 0.5, 0.5};
  Mark mark;
  mark.name = "target";
  mark.size_m = size_m;
  mark.colour = {220 / 255.0, 20 / 255.0, 20 / 255.0};
  mark.position_m = mark_m;
  mark.yaw_rad = yaw_rad;
  world.marks.push_back(mark);
  const auto model = test::ers7();
  Simulator sim(model, world, physics_only());
  crouch(sim);
  if (place) place(sim);
  CameraFrame frame;
  frame.image = sim.render_head();
  const JointVector q = sim.measured_joints();
  frame.head = head_angles(q);
  auto detector = test::configured_plugin<Detector>(detector_name);
  if (!detector) return {};
  Image accepted;
  std::vector<Detection> d = detector->detect(frame, &accepted);
  mark_self_occlusion(d, accepted, *model, q, frame.head);
  return d;
}

TEST(SelfOcclusion, MarkPartlyUnderTheLeftFrontPawIsPartlyHidden) {
  // The eval episode of tests/simulator's HoughShapeFindsAMarkThePawPartlyHides: the left front
  // paw's ball stands on one corner of the 4 cm square.
  // Either detector's accepted pixels (hough_shape's: the edges of mark-coloured regions) touch
  // the paw.
  for (const char* detector : {"color_mask", "hough_shape"}) {
    const std::vector<Detection> d =
        detect_after_crouch({0.1025, 0.0543}, 1.53, 0.04, nullptr, detector);
    ASSERT_FALSE(d.empty()) << detector;
    EXPECT_TRUE(d[0].partly_hidden) << detector;
    EXPECT_EQ(d[0].hidden_by, "robot: lf_paw") << detector;
  }
}

TEST(SelfOcclusion, MarkInTheOpenIsWhole) {
  // Where the ray through a pixel far from the robot's silhouette (and from the border) meets the
  // floor, from the simulator's own camera pose.
  const auto model = test::ers7();
  const std::vector<Detection> d = detect_after_crouch({0.3, 0.0}, 0.0, 0.02, [&](Simulator& sim) {
    const JointVector q = sim.measured_joints();
    const PinholeIntrinsics& k = model->camera().intrinsics();
    const Silhouette s = robot_silhouette(*model, q, head_angles(q), k, k.width_px, k.height_px);
    // A 2 cm mark is ≈ 55 px wide there: keep 35 px from the border, as far from the robot's
    // pixels as that allows.
    std::vector<Eigen::Vector2d> robot_px;
    for (int v = 0; v < k.height_px; ++v)
      for (int u = 0; u < k.width_px; ++u)
        if (s.at(u, v)) robot_px.emplace_back(u, v);
    Eigen::Vector2d best(-1, -1);
    double best_clearance = 0.0;
    for (int v = 35; v < k.height_px - 35; v += 4)
      for (int u = 35; u < k.width_px - 35; u += 4) {
        double clearance = 1e9;
        for (const Eigen::Vector2d& r : robot_px)
          clearance = std::min(clearance, (r - Eigen::Vector2d(u, v)).lpNorm<Eigen::Infinity>());
        if (clearance > best_clearance) {
          best_clearance = clearance;
          best = Eigen::Vector2d(u, v);
        }
      }
    ASSERT_GT(best_clearance, 40.0);
    ASSERT_GE(best.x(), 0.0) << "no clear part of the image";
    const Pose body = sim.body_pose();
    const CameraPose cam = sim.camera_in_body();
    const Eigen::Vector3d cam_w = body.rotation * cam.position_m + body.position_m;
    const Eigen::Vector3d ray_w = body.rotation * cam.axes * pixel_ray(k, best);
    ASSERT_LT(ray_w.z(), 0.0);
    const Eigen::Vector3d hit = cam_w + ray_w * (-cam_w.z() / ray_w.z());
    sim.place_mark("target", hit.head<2>(), 0.0);
  });
  ASSERT_FALSE(d.empty());
  EXPECT_FALSE(d[0].partly_hidden)
      << d[0].hidden_by << " box " << d[0].box.u_min << "," << d[0].box.v_min << " "
      << d[0].box.u_max << "," << d[0].box.v_max;
}

}  // namespace
}  // namespace pawprint::sim
