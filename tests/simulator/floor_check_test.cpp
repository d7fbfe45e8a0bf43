// SPDX-License-Identifier: Apache-2.0
// The floor check (runtime/floor_check.hpp) on frames the simulator renders: real marks at any
// yaw and distance are kept as the whole mark, red and red-orange balls and boxes and red patches
// of the wrong size are rejected, with both detectors. The truth is the rendered world (what was
// placed where), not the check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "configured_plugin.hpp"
#include "pawprint/core/detector.hpp"
#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/runtime/floor_check.hpp"
#include "pawprint/runtime/self_occlusion.hpp"
#include "pawprint/sim/eval/sampling.hpp"
#include "pawprint/sim/floor_survey.hpp"
#include "pawprint/sim/simulator.hpp"
#include "robot_fixture.hpp"

namespace pawprint::sim {
namespace {

// Head poses the reach behaviour looks from in reach_stance: three of the lookup-table config's
// locate poses beside the paws (configs/reach_mark_lut.yaml), and the sweep's two higher tilts
// (behaviors/reach_mark.yaml).
const std::vector<HeadAngles> kHeads{{-1.30, 0.80, -0.26},
                                     {-1.00, -0.70, -0.26},
                                     {-0.85, 0.40, -0.26},
                                     {-0.75, -0.4, -0.2},
                                     {-0.35, 0.3, -0.2}};

JointVector stance_with_head(const HeadAngles& head) {
  JointVector q = test::ers7()->posture("reach_stance");
  set_head_angles(q, head);
  return q;
}

World plain_world() {
  World w = default_world();
  w.marks.clear();
  w.distractors.clear();
  return w;
}

std::unique_ptr<Detector> detector(const std::string& name) {
  PluginContext context;
  context.robot = test::ers7();
  return test::configured_plugin<Detector>(name, "", context);
}

std::unique_ptr<FloorMapper> calibration_mapper() {
  PluginContext context;
  context.robot = test::ers7();
  return test::configured_plugin<FloorMapper>("calibration", "", context);
}

// `samples` real marks of the model's size placed over the view of `head` in world `w` at random
// yaws (FloorSurvey's measure_accuracy), each detection held to the floor check.
AccuracyReport rendered_marks(World w, const HeadAngles& head, const MarkModel& mark,
                              const FloorMapper& mapper, Detector& det, int samples,
                              std::uint64_t seed) {
  Mark m;
  m.name = "mark";
  m.size_m = mark.size_m;
  w.marks.push_back(m);
  FloorSurvey survey(test::ers7(), w, stance_with_head(head));
  AccuracyOptions o;
  o.samples = samples;
  o.seed = seed;
  o.mark = &mark;
  return measure_accuracy(survey, mapper, &det, o);
}

// Real 40 mm squares placed over the view of each head pose at random yaws (FloorSurvey's
// measure_accuracy): the first detection of each, after the self-occlusion check, must be judged
// plausible, and the whole mark unless partly hidden.
TEST(FloorCheck, RenderedMarksAreKeptAtAnyYawAndDistance) {
  const MarkModel mark;  // a 40 mm square, the world's mark
  for (const char* name : {"color_mask", "hough_shape"}) {
    auto det = detector(name);
    auto mapper = calibration_mapper();
    ASSERT_TRUE(det && mapper);
    int checked = 0, plausible = 0, whole = 0;
    for (const HeadAngles& head : kHeads) {
      const AccuracyReport r = rendered_marks(plain_world(), head, mark, *mapper, *det, 60, 7);
      checked += r.floor_checked;
      plausible += r.floor_plausible;
      whole += r.floor_whole;
      for (const std::string& why : r.floor_rejections) ADD_FAILURE() << name << ": " << why;
      std::printf(
          "%s head (%.2f, %.2f): %d placed, %d checked, elongation median %.3f max %.3f, hue "
          "offset median %.1f max %.1f deg\n",
          name, head.tilt_rad, head.pan_rad, r.placed, r.floor_checked, r.floor_elongation.median_m,
          r.floor_elongation.max_m, r.floor_hue_offset.median_m, r.floor_hue_offset.max_m);
    }
    EXPECT_GE(checked, 200) << name;
    EXPECT_EQ(plausible, checked) << name;
    EXPECT_GE(whole, 0.97 * checked) << name;
  }
}

// The same on every floor and lighting the eval varies (eval/sampling.hpp: variation_floors,
// variation_lightings; the light slanted as the eval may draw it), with both detectors: issue 19's
// target is >= 99 % of real marks kept. Fewer marks per view than above (8 combinations).
TEST(FloorCheck, RenderedMarksAreKeptOnEveryFloorAndLighting) {
  const MarkModel mark;
  for (const char* name : {"color_mask", "hough_shape"}) {
    auto det = detector(name);
    auto mapper = calibration_mapper();
    ASSERT_TRUE(det && mapper);
    for (const auto& [floor_name, floor] : variation_floors()) {
      for (const auto& [light_name, lighting] : variation_lightings()) {
        int checked = 0, plausible = 0;
        for (const HeadAngles& head : {kHeads[0], kHeads[1], kHeads[3]}) {
          World w = plain_world();
          w.floor = floor;
          w.lighting = lighting;
          w.lighting.direction = {0.4, -0.3, -1.0};
          const AccuracyReport r = rendered_marks(w, head, mark, *mapper, *det, 15, 11);
          checked += r.floor_checked;
          plausible += r.floor_plausible;
          for (const std::string& why : r.floor_rejections)
            std::printf("  %s on %s, %s: rejected %s\n", name, floor_name.c_str(),
                        light_name.c_str(), why.c_str());
        }
        std::printf("%s on %s, %s: %d of %d kept\n", name, floor_name.c_str(), light_name.c_str(),
                    plausible, checked);
        EXPECT_GE(checked, 20) << name << " " << floor_name << " " << light_name;
        EXPECT_GE(plausible, 0.99 * checked) << name << " " << floor_name << " " << light_name;
      }
    }
  }
}

struct Thing {
  DistractorKind kind;
  double size_m;
  Rgb colour;
};

// Red and red-orange balls, boxes and an open cup, flat red patches of a size no mark has and a
// red-orange one of the mark's size (its hue is 16°, the mark's red 0° ± 10°), one at a time, at
// floor points seen by a grid of pixels in each head pose: every one the detector reports whole in
// the image (not cut by its edge, not touching the robot) must be rejected by the floor check. A
// detection of nothing (the colour may not pass the detector's test) is counted, not judged.
TEST(FloorCheck, RenderedBallsBoxesCupsAndWrongSizedPatchesAreRejected) {
  const MarkModel mark;
  const std::vector<Thing> things{
      {DistractorKind::ball, 0.03, {0.85, 0.1, 0.1}},
      {DistractorKind::ball, 0.04, {0.85, 0.1, 0.1}},
      {DistractorKind::ball, 0.05, {1.0, 0.3, 0.05}},
      {DistractorKind::box, 0.03, {0.85, 0.1, 0.1}},
      {DistractorKind::box, 0.04, {0.85, 0.1, 0.1}},
      {DistractorKind::box, 0.045, {1.0, 0.3, 0.05}},
      {DistractorKind::cup, 0.045, {0.85, 0.1, 0.1}},
      {DistractorKind::patch, 0.02, {0.85, 0.1, 0.1}},
      {DistractorKind::patch, 0.075, {0.85, 0.1, 0.1}},
      // The mark's size and shape in red-orange: only its colour class tells it from the mark.
      {DistractorKind::square_patch, 0.04, {1.0, 0.3, 0.05}},
  };
  const auto robot = test::ers7();
  const PinholeIntrinsics& k = robot->camera().intrinsics();
  auto mapper = calibration_mapper();
  std::vector<std::unique_ptr<Detector>> detectors;
  detectors.push_back(detector("color_mask"));
  detectors.push_back(detector("hough_shape"));
  ASSERT_TRUE(mapper && detectors[0] && detectors[1]);
  int judged[2] = {0, 0}, rejected[2] = {0, 0};
  double closest = 1e9;
  for (const HeadAngles& head : kHeads) {
    const JointVector q = stance_with_head(head);
    const ViewGeometry view = view_geometry(*robot, q, head);
    for (double v : {0.4, 0.75}) {
      for (double u : {0.25, 0.5, 0.75}) {
        const Eigen::Vector3d ray =
            view.camera.axes * pixel_ray(k, {u * k.width_px, v * k.height_px});
        const double down = -view.floor.normal.dot(ray);
        if (down <= 1e-3) continue;
        const double t =
            (view.floor.normal.dot(view.camera.position_m) - view.floor.offset_m) / down;
        const Eigen::Vector3d p = view.camera.position_m + t * ray;
        if (p.head<2>().norm() > 0.5) continue;
        for (const Thing& thing : things) {
          World w = plain_world();
          Distractor d;
          d.name = "thing";
          d.kind = thing.kind;
          d.size_m = thing.size_m;
          d.colour = thing.colour;
          SimOptions options;
          options.camera_rate_hz = 0.0;
          // The robot starts at the world origin facing +x: body x, y are world x, y near it.
          d.position_m = p.head<2>();
          w.distractors.push_back(d);
          Simulator sim(robot, w, options);
          sim.set_state(sim.standing_pose(q), q);
          CameraFrame frame;
          frame.image = sim.render_head();
          frame.head = head;
          for (int i = 0; i < 2; ++i) {
            auto found = detect_with_self_occlusion(*detectors[i], frame, *robot, q);
            for (Detection& det : found) {
              if (det.partly_hidden) continue;
              check_on_floor(det, frame.image, *mapper, view, mark);
              if (thing.kind == DistractorKind::square_patch) {
                EXPECT_NE(det.floor.why.find("hue"), std::string::npos)
                    << "a red-orange patch of the mark's size rejected for its hue, not: "
                    << det.floor.why;
              }
              ++judged[i];
              rejected[i] += !det.floor.plausible;
              if (det.floor.plausible) {
                ADD_FAILURE() << (i == 0 ? "color_mask" : "hough_shape") << " kept a "
                              << distractor_kind_name(thing.kind) << " of " << thing.size_m
                              << " m at (" << p.x() << ", " << p.y() << "): size "
                              << det.floor.size_m << " m, elongation " << det.floor.elongation
                              << ", corner ratio " << det.floor.corner_ratio;
              }
              if (det.floor.from_outline) closest = std::min(closest, det.floor.elongation);
            }
          }
        }
      }
    }
  }
  std::printf(
      "judged %d (color_mask), %d (hough_shape); rejected %d, %d; the least elongated %.3f\n",
      judged[0], judged[1], rejected[0], rejected[1], closest);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(judged[i], 40) << i;
    EXPECT_EQ(rejected[i], judged[i]) << "detector " << i;
  }
}

}  // namespace
}  // namespace pawprint::sim
