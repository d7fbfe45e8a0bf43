// SPDX-License-Identifier: Apache-2.0
// The self-occlusion helper (runtime/self_occlusion.hpp) on synthetic masks: a detection is partly
// hidden when an accepted pixel lies within touch_px of a robot pixel, or when its box touches the
// image border; otherwise not.
#include <gtest/gtest.h>

#include "pawprint/runtime/self_occlusion.hpp"
#include "robot_fixture.hpp"

namespace pawprint {
namespace {

constexpr int kW = 60;
constexpr int kH = 40;

// A filled disc of accepted pixels and its detection.
struct Scene {
  Image mask = Image::make(kW, kH, PixelFormat::mono8);
  Silhouette robot;
  std::vector<Detection> detections;
  Scene() {
    robot.width_px = kW;
    robot.height_px = kH;
    robot.mask.assign(kW * kH, 0);
  }
  void disc(int cu, int cv, int r) {
    Detection d;
    d.box = PixelBox{cu - r, cv - r, cu + r, cv + r};
    for (int v = cv - r; v <= cv + r; ++v)
      for (int u = cu - r; u <= cu + r; ++u)
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= r * r) mask.row(v)[u] = 255;
    d.centre_px = Eigen::Vector2d(cu, cv);
    detections.push_back(d);
  }
  void robot_column(int u0, int u1) {  // robot pixels in columns u0..u1, every row
    for (int v = 0; v < kH; ++v)
      for (int u = u0; u <= u1; ++u) robot.mask[static_cast<std::size_t>(v * kW + u)] = 1;
  }
  void run() {
    classify_occlusion(detections, mask, robot,
                       [](int u, int) { return u < kW / 2 ? std::string("lf_paw") : "rf_paw"; });
  }
};

TEST(SelfOcclusion, ClearMarkIsNotHidden) {
  Scene s;
  s.disc(30, 20, 6);
  s.robot_column(40, 45);  // 4 px beyond the disc's right edge (36) and its box
  s.run();
  EXPECT_FALSE(s.detections[0].partly_hidden);
  EXPECT_EQ(s.detections[0].hidden_by, "");
}

TEST(SelfOcclusion, RobotWithinTwoPixelsHidesIt) {
  for (const int gap : {1, 2, 3}) {
    Scene s;
    s.disc(20, 20, 6);                       // right edge at u = 26
    s.robot_column(26 + gap, 26 + gap + 5);  // robot starts `gap` px to the right
    s.run();
    EXPECT_EQ(s.detections[0].partly_hidden, gap <= 2) << gap;
    EXPECT_EQ(s.detections[0].hidden_by, gap <= 2 ? "robot: lf_paw" : "") << gap;
  }
}

TEST(SelfOcclusion, OnlyTheAcceptedPixelsCount) {
  // The robot pixel lies inside the detection's box corner, but no accepted pixel is near it
  // (the disc does not fill the box's corners).
  Scene s;
  s.disc(30, 20, 8);
  s.robot.mask[static_cast<std::size_t>(12 * kW + 22)] = 1;  // the box's top-left corner
  s.run();
  EXPECT_FALSE(s.detections[0].partly_hidden);
}

TEST(SelfOcclusion, BoxAtTheBorderIsCutOffByTheImageEdge) {
  Scene s;
  s.disc(5, 20, 5);   // touches u = 0
  s.disc(30, 34, 5);  // touches v = 39
  s.disc(30, 15, 5);  // inside
  s.run();
  EXPECT_TRUE(s.detections[0].partly_hidden);
  EXPECT_EQ(s.detections[0].hidden_by, "image edge");
  EXPECT_EQ(s.detections[1].hidden_by, "image edge");
  EXPECT_FALSE(s.detections[2].partly_hidden);
}

TEST(SelfOcclusion, RobotIsNamedBeforeTheEdgeAndByMostTouchingPixels) {
  Scene s;
  s.disc(5, 20, 5);
  s.robot_column(10, 12);  // touches the disc's right side; the box also touches u = 0
  s.run();
  EXPECT_EQ(s.detections[0].hidden_by, "robot: lf_paw");
  Scene t;
  t.disc(30, 20, 5);
  t.robot_column(27, 40);  // over the disc: most touching pixels have u >= 30 → rf_paw
  t.run();
  EXPECT_EQ(t.detections[0].hidden_by, "robot: rf_paw");
}

TEST(SelfOcclusion, RegionsAreTheGrownBoxesClipped) {
  std::vector<Detection> d(1);
  d[0].box = PixelBox{1, 10, 20, 30};
  const std::vector<PixelRect> r = occlusion_regions(d, kW, kH);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].u_min, 0);
  EXPECT_EQ(r[0].v_min, 6);
  EXPECT_EQ(r[0].u_max, 24);
  EXPECT_EQ(r[0].v_max, 34);
}

TEST(SelfOcclusion, RobotModelWithoutAPartInViewMarksNothing) {
  // The shipped robot looking straight ahead sees none of itself: a mark in the middle of the
  // image stays whole; the same mark at the border is cut off.
  const auto model = test::ers7();
  const PinholeIntrinsics& k = model->camera().intrinsics();
  Image mask = Image::make(k.width_px, k.height_px, PixelFormat::mono8);
  std::vector<Detection> d(2);
  d[0].box = PixelBox{90, 70, 110, 90};
  d[1].box = PixelBox{0, 70, 10, 90};
  for (const Detection& det : d)
    for (int v = det.box.v_min; v <= det.box.v_max; ++v)
      for (int u = det.box.u_min; u <= det.box.u_max; ++u) mask.row(v)[u] = 255;
  mark_self_occlusion(d, mask, *model, model->default_posture(), HeadAngles{0.0, 0.0, 0.3});
  EXPECT_FALSE(d[0].partly_hidden) << d[0].hidden_by;
  EXPECT_EQ(d[1].hidden_by, "image edge");
}

}  // namespace
}  // namespace pawprint
