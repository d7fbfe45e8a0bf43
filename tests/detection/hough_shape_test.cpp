// SPDX-License-Identifier: Apache-2.0
// hough_shape specifics: finding shapes does not depend on colour (the gate decides), the luma
// channel, settings.
#include <gtest/gtest.h>

#include "pawprint/hough_shape/hough_shape_core.hpp"
#include "scene.hpp"

namespace pawprint {
namespace {

using hough_shape::EvidenceChannel;
using hough_shape::HoughShapeCore;
using hough_shape::HoughShapeSettings;

scenes::Scene orange_disc_scene() {
  scenes::SceneSpec s;
  s.name = "orange disc";
  scenes::FlatObject d;
  d.shape = scenes::Shape::disc;
  d.colour = scenes::kOrange;
  d.at_px = {120.4, 70.2};
  s.marks.push_back(d);  // not a mark for the gate; its truth still says where it is
  return scenes::render(s);
}

TEST(HoughShape, FindsShapesOfAnyColourWithTheGateOffAndOnlyMarksWithItOn) {
  const scenes::Scene scene = orange_disc_scene();
  HoughShapeSettings s;
  s.color_gate = false;
  const auto found = HoughShapeCore(s).detect(scene.rgb);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].shape, "disc");
  EXPECT_LT((found[0].centre_px - scene.truth[0].centre_px).norm(), 1.0);
  s.color_gate = true;
  EXPECT_TRUE(HoughShapeCore(s).detect(scene.rgb).empty());
}

TEST(HoughShape, LumaChannelFindsTheMarkOnACheckerFloorThroughTheGate) {
  scenes::SceneSpec spec;
  spec.name = "checker";
  spec.floor = scenes::Floor::checker;
  scenes::FlatObject m;
  m.at_px = {98.3, 84.6};
  spec.marks.push_back(m);
  const scenes::Scene scene = scenes::render(spec);
  HoughShapeSettings s;
  s.channel = EvidenceChannel::luma;  // every tile edge is an edge now
  Image edges;
  const auto found = HoughShapeCore(s).detect(scene.rgb, &edges);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].shape, "square");
  EXPECT_LT((found[0].centre_px - scene.truth[0].centre_px).norm(), 1.0);
  // The accepted mask (what the self-occlusion test reads as the detection's pixels): with the
  // gate only the edges of mark-coloured regions, so the mark's outline is in it and the tile
  // edges elsewhere are not; without the gate every Canny edge is.
  const PixelBox& b = found[0].box;
  const auto count = [&](const Image& mask, bool near_mark) {
    int n = 0;
    for (int v = 0; v < mask.height; ++v)
      for (int u = 0; u < mask.width; ++u) {
        const bool near =
            u >= b.u_min - 3 && u <= b.u_max + 3 && v >= b.v_min - 3 && v <= b.v_max + 3;
        if (near == near_mark) n += mask.row(v)[u] == 255;
      }
    return n;
  };
  const int perimeter_px = 2 * (b.u_max - b.u_min + b.v_max - b.v_min);
  EXPECT_GT(count(edges, true), 0.7 * perimeter_px) << "the mark's outline";
  EXPECT_EQ(count(edges, false), 0) << "tile edges away from the mark";
  HoughShapeSettings ungated = s;
  ungated.color_gate = false;
  Image all_edges;
  (void)HoughShapeCore(ungated).detect(scene.rgb, &all_edges);
  EXPECT_GT(count(all_edges, false), 100) << "every tile edge, without the gate";
}

TEST(HoughShape, NoMarkColouredPixelMeansNoSearch) {
  scenes::SceneSpec spec;
  spec.name = "grey";
  const scenes::Scene scene = scenes::render(spec);
  Image edges;
  EXPECT_TRUE(HoughShapeCore({}).detect(scene.rgb, &edges).empty());
  ASSERT_EQ(edges.width, 208);
  for (std::uint8_t x : edges.data) ASSERT_EQ(x, 0);
}

TEST(HoughShape, RejectsBadSettings) {
  auto bad = [](auto change) {
    HoughShapeSettings s;
    change(s);
    EXPECT_THROW(HoughShapeCore{s}, std::invalid_argument);
  };
  bad([](HoughShapeSettings& s) { s.min_radius_px = 10, s.max_radius_px = 5; });
  bad([](HoughShapeSettings& s) { s.min_area_px = 100, s.max_area_px = 50; });
  bad([](HoughShapeSettings& s) { s.discs = false, s.squares = false; });
  bad([](HoughShapeSettings& s) { s.blur_sigma_px = 2.5; });
  bad([](HoughShapeSettings& s) { s.polygon_epsilon = 0.0; });
}

}  // namespace
}  // namespace pawprint
