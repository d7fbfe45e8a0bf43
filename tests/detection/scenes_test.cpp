// SPDX-License-Identifier: Apache-2.0
// The generator's ground truth checked against geometry it does not use: the analytic centroid of
// the projected square, and the pinhole projection of points of the floor.
#include <set>

#include <gtest/gtest.h>

#include "scene.hpp"

namespace pawprint::scenes {
namespace {

TEST(Scenes, AlphaCentroidEqualsTheAnalyticCentroidOfTheProjectedShape) {
  int checked = 0;
  for (const Scene& scene : standard_set()) {
    const SceneSpec& spec = scene.spec;
    ASSERT_EQ(scene.truth.size(), spec.marks.size());
    for (std::size_t i = 0; i < spec.marks.size(); ++i) {
      const Truth& t = scene.truth[i];
      if (t.visible_fraction < 0.999) continue;
      double area = 0;
      const Eigen::Vector2d c =
          polygon_centroid(projected_outline(spec.marks[i], spec.camera), &area);
      EXPECT_LT((t.centre_px - c).norm(), 0.05) << spec.name;
      EXPECT_NEAR(t.area_px / area, 1.0, 0.03) << spec.name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(Scenes, HomographyIsThePinholeViewOfTheFloor) {
  FlatObject o;
  o.distance_m = 0.2;
  o.depression_deg = 30;
  const Camera cam;
  const Eigen::Matrix3d h = object_homography(o, cam);
  // The object's centre is on the optical axis (at_px = principal point), 0.2 m away.
  Eigen::Vector3d c = h * Eigen::Vector3d(0, 0, 1);
  EXPECT_NEAR(c.x() / c.z(), cam.cx, 1e-9);
  EXPECT_NEAR(c.y() / c.z(), cam.cy, 1e-9);
  // A point 1 cm to the left on the floor: camera x = -0.01, depth 0.2 → u = cx - fx 0.05.
  Eigen::Vector3d l = h * Eigen::Vector3d(0, 0.01, 1);
  EXPECT_NEAR(l.x() / l.z(), cam.cx - cam.fx * 0.05, 1e-9);
  // A point 1 cm further away: camera y = -0.01 sin 30°, z = 0.2 + 0.01 cos 30°.
  Eigen::Vector3d f = h * Eigen::Vector3d(0.01, 0, 1);
  EXPECT_NEAR(f.y() / f.z(), cam.cy + cam.fy * (-0.005) / (0.2 + 0.01 * std::cos(M_PI / 6)), 1e-9);
}

TEST(Scenes, TheSetCoversWhatTheIssueAsksFor) {
  std::set<std::string> groups, names;
  int partial = 0, none = 0, lights = 0, distractors = 0;
  for (const Scene& scene : standard_set()) {
    const SceneSpec& spec = scene.spec;
    groups.insert(spec.group);
    EXPECT_TRUE(names.insert(spec.name).second) << "duplicate name " << spec.name;
    for (const Truth& t : scene.truth) partial += t.visible_fraction < 0.9;
    none += spec.marks.empty();
    lights += !spec.lights.empty();
    distractors += !spec.distractors.empty();
  }
  for (const char* g : {"distance", "size", "position", "perspective", "partial", "lighting",
                        "noise", "floor", "light", "distractor", "none", "several", "hard"}) {
    EXPECT_TRUE(groups.count(g)) << g;
  }
  EXPECT_GE(partial, 6);
  EXPECT_GE(none, 20);
  EXPECT_GE(lights, 5);
  EXPECT_GE(distractors, 10);
}

}  // namespace
}  // namespace pawprint::scenes
