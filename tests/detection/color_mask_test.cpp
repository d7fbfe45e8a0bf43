// SPDX-License-Identifier: Apache-2.0
// color_mask against the straightforward sliding window (reference_color_mask.hpp), on every test
// image and on random frames, plus cases whose answer follows from how they were drawn.
#include <random>

#include <gtest/gtest.h>

#include "pawprint/color_mask/color_mask_core.hpp"
#include "reference_color_mask.hpp"
#include "scene.hpp"

namespace pawprint {
namespace {

using color_mask::ColorMaskCore;
using color_mask::ColorMaskSettings;

void expect_same(const std::vector<Detection>& got, const std::vector<Detection>& want,
                 const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    // Exact: both sum integer coordinates and divide once.
    EXPECT_EQ(got[i].centre_px.x(), want[i].centre_px.x()) << what << " #" << i;
    EXPECT_EQ(got[i].centre_px.y(), want[i].centre_px.y()) << what << " #" << i;
    EXPECT_EQ(got[i].box.u_min, want[i].box.u_min) << what << " #" << i;
    EXPECT_EQ(got[i].box.u_max, want[i].box.u_max) << what << " #" << i;
    EXPECT_EQ(got[i].box.v_min, want[i].box.v_min) << what << " #" << i;
    EXPECT_EQ(got[i].box.v_max, want[i].box.v_max) << what << " #" << i;
    EXPECT_EQ(got[i].pixel_count, want[i].pixel_count) << what << " #" << i;
    EXPECT_EQ(got[i].score, want[i].score) << what << " #" << i;
    EXPECT_EQ(got[i].confidence, want[i].confidence) << what << " #" << i;
  }
}

void compare_with_reference(const Image& image, const ColorMaskSettings& s, const std::string& what,
                            int* detections_seen = nullptr) {
  ColorMaskCore core(s);
  Image mask;
  const std::vector<Detection> got = core.detect(image, &mask);
  std::vector<std::uint8_t> accepted;
  const std::vector<Detection> want = reference::color_mask(image, s, &accepted);
  expect_same(got, want, what);
  ASSERT_EQ(mask.width, image.width) << what;
  ASSERT_EQ(mask.height, image.height) << what;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      ASSERT_EQ(mask.row(v)[u], accepted[v * image.width + u] ? 255 : 0)
          << what << " at " << u << "," << v;
    }
  }
  if (detections_seen != nullptr) *detections_seen += static_cast<int>(got.size());
}

TEST(ColorMask, EqualsTheSlidingWindowReferenceOnEveryTestImage) {
  int seen = 0;
  const ColorMaskSettings defaults;
  for (const scenes::Scene& scene : scenes::standard_set()) {
    const scenes::SceneSpec& spec = scene.spec;
    compare_with_reference(scene.rgb, defaults, spec.name + " rgb", &seen);
    compare_with_reference(vision::rgb_to_ycbcr_ers7(scene.rgb), defaults, spec.name + " ycbcr",
                           &seen);
  }
  EXPECT_GT(seen, 100) << "the comparison must cover frames with marks";
}

TEST(ColorMask, EqualsTheReferenceForOtherWindowSizesAndSettings) {
  const std::vector<scenes::Scene>& all = scenes::standard_set();
  int seen = 0;
  for (std::size_t i = 0; i < all.size(); i += 9) {
    const scenes::Scene& scene = all[i];
    const Image ycc = vision::rgb_to_ycbcr_ers7(scene.rgb);
    for (int k : {1, 3, 5, 15, 21}) {
      ColorMaskSettings s;
      s.window_px = k;
      s.min_window_fill = k == 1 ? 1.0 : 0.3;
      s.min_pixel_count = 5;
      s.max_marks = 3;
      s.color.space = k % 2 ? vision::ColorSpace::automatic : vision::ColorSpace::rgb;
      compare_with_reference(scene.rgb, s, all[i].spec.name + " k=" + std::to_string(k), &seen);
      s.color.space = vision::ColorSpace::ycbcr;
      compare_with_reference(scene.rgb, s,
                             all[i].spec.name + " ycbcr thresholds on rgb, k=" + std::to_string(k),
                             &seen);
      s.color.space = vision::ColorSpace::rgb;
      compare_with_reference(
          ycc, s, all[i].spec.name + " rgb thresholds on ycbcr, k=" + std::to_string(k), &seen);
    }
  }
  EXPECT_GT(seen, 20);
}

// Random frames: speckle and blobs of red on random backgrounds, odd sizes, windows larger than
// the frame, ties everywhere.
TEST(ColorMask, EqualsTheReferenceOnRandomFrames) {
  std::mt19937 rng(20240601);
  int seen = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = std::uniform_int_distribution<int>(1, 47)(rng);
    const int h = std::uniform_int_distribution<int>(1, 33)(rng);
    Image im = Image::make(w, h, PixelFormat::rgb8);
    const double p_red = std::uniform_real_distribution<double>(0.0, 0.6)(rng);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        std::uint8_t* px = im.row(v) + 3 * u;
        if (std::bernoulli_distribution(p_red)(rng)) {
          px[0] = 200;
          px[1] = 20;
          px[2] = 30;
        } else {
          for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(rng() & 255);
        }
      }
    }
    const int blobs = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int b = 0; b < blobs; ++b) {
      const int bu = std::uniform_int_distribution<int>(0, w - 1)(rng);
      const int bv = std::uniform_int_distribution<int>(0, h - 1)(rng);
      const int bs = std::uniform_int_distribution<int>(1, 12)(rng);
      for (int v = bv; v < std::min(h, bv + bs); ++v) {
        for (int u = bu; u < std::min(w, bu + bs); ++u) {
          im.row(v)[3 * u] = 230;
          im.row(v)[3 * u + 1] = 40;
          im.row(v)[3 * u + 2] = 35;
        }
      }
    }
    ColorMaskSettings s;
    s.window_px = 2 * std::uniform_int_distribution<int>(0, 20)(rng) + 1;
    s.min_window_fill = std::uniform_real_distribution<double>(0.0, 0.9)(rng);
    s.min_pixel_count = std::uniform_int_distribution<int>(1, 30)(rng);
    s.max_marks = std::uniform_int_distribution<int>(1, 6)(rng);
    const std::string what = "trial " + std::to_string(trial) + " " + std::to_string(w) + "x" +
                             std::to_string(h) + " k=" + std::to_string(s.window_px);
    compare_with_reference(im, s, what, &seen);
    compare_with_reference(vision::rgb_to_ycbcr_ers7(im), s, what + " ycbcr", &seen);
  }
  EXPECT_GT(seen, 200);
}

Image grey_frame(int w = 208, int h = 160, std::uint8_t level = 128) {
  Image im = Image::make(w, h, PixelFormat::rgb8);
  std::fill(im.data.begin(), im.data.end(), level);
  return im;
}

void paint(Image& im, int u0, int v0, int u1, int v1, vision::Rgb c) {
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      im.row(v)[3 * u] = c.r;
      im.row(v)[3 * u + 1] = c.g;
      im.row(v)[3 * u + 2] = c.b;
    }
  }
}

TEST(ColorMask, RectangleGivesItsExactCentreBoxAndCount) {
  Image im = grey_frame();
  paint(im, 40, 100, 51, 106, scenes::kRed);  // 12 × 7 pixels
  ColorMaskCore core({});
  for (const Image& frame : {im, vision::rgb_to_ycbcr_ers7(im)}) {
    const auto d = core.detect(frame);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_DOUBLE_EQ(d[0].centre_px.x(), 45.5);
    EXPECT_DOUBLE_EQ(d[0].centre_px.y(), 103.0);
    EXPECT_EQ(d[0].box.u_min, 40);
    EXPECT_EQ(d[0].box.u_max, 51);
    EXPECT_EQ(d[0].box.v_min, 100);
    EXPECT_EQ(d[0].box.v_max, 106);
    EXPECT_EQ(d[0].pixel_count, 84);
    EXPECT_EQ(d[0].score, 63) << "a 9×9 window over a 7-row mark holds 9 × 7 pixels";
    EXPECT_DOUBLE_EQ(d[0].confidence, 63.0 / 81.0);
  }
}

TEST(ColorMask, SeveralMarksComeBestFirstAndAllAreReported) {
  Image im = grey_frame();
  paint(im, 10, 10, 14, 16, scenes::kRed);      // 5 × 7: best window 35
  paint(im, 100, 50, 129, 79, scenes::kRed);    // 30 × 30: full window 81
  paint(im, 180, 130, 187, 137, scenes::kRed);  // 8 × 8: 64
  ColorMaskSettings s;
  s.min_window_fill = 0.3;
  const auto d = ColorMaskCore(s).detect(im);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d[0].centre_px.x(), 114.5);
  EXPECT_DOUBLE_EQ(d[1].centre_px.x(), 183.5);
  EXPECT_DOUBLE_EQ(d[2].centre_px.x(), 12.0);
  EXPECT_DOUBLE_EQ(d[2].centre_px.y(), 13.0);
  EXPECT_GE(d[0].score, d[1].score);
  EXPECT_GE(d[1].score, d[2].score);
  s.max_marks = 2;
  EXPECT_EQ(ColorMaskCore(s).detect(im).size(), 2u);
}

TEST(ColorMask, ThresholdsDecide) {
  Image im = grey_frame();
  paint(im, 50, 50, 69, 69, scenes::kRed);
  ColorMaskSettings s;
  EXPECT_EQ(ColorMaskCore(s).detect(im).size(), 1u);
  s.color.rgb.r_min = 201;  // the mark's red is 200
  EXPECT_TRUE(ColorMaskCore(s).detect(im).empty());
  s = {};
  s.min_pixel_count = 401;  // the mark has 400 pixels
  EXPECT_TRUE(ColorMaskCore(s).detect(im).empty());
  s = {};
  Image small = grey_frame();
  paint(small, 50, 50, 55, 55, scenes::kRed);  // 36 pixels < 0.5 × 81
  s.min_window_fill = 0.5;
  EXPECT_TRUE(ColorMaskCore(s).detect(small).empty());
  s.min_window_fill = 0.44;  // 36 / 81 = 0.444
  EXPECT_EQ(ColorMaskCore(s).detect(small).size(), 1u);
}

TEST(ColorMask, EmptyAndUnsupportedFrames) {
  ColorMaskCore core({});
  Image mask;
  EXPECT_TRUE(core.detect(Image{}, &mask).empty());
  EXPECT_TRUE(core.detect(grey_frame(), &mask).empty());
  EXPECT_EQ(mask.format, PixelFormat::mono8);
  EXPECT_THROW(core.detect(Image::make(8, 8, PixelFormat::mono8)), std::invalid_argument);
  // Frames of changing sizes through one detector.
  Image a = grey_frame(30, 20);
  paint(a, 3, 3, 12, 12, scenes::kRed);
  EXPECT_EQ(core.detect(a).size(), 1u);
  EXPECT_TRUE(core.detect(grey_frame(31, 21)).empty());
  EXPECT_EQ(core.detect(a).size(), 1u);
}

TEST(ColorMask, RejectsBadSettings) {
  for (int k : {0, 2, 64, 65, -1}) {
    ColorMaskSettings s;
    s.window_px = k;
    EXPECT_THROW(ColorMaskCore{s}, std::invalid_argument) << k;
  }
  ColorMaskSettings s;
  s.min_window_fill = 1.5;
  EXPECT_THROW(ColorMaskCore{s}, std::invalid_argument);
}

// Forcing one threshold set makes RGB and YCbCr input exactly equivalent: the plugin converts
// the pixel the same way the whole-frame conversion does.
TEST(ColorMask, ForcedColourSpaceGivesIdenticalResultsOnRgbAndYCbCrFrames) {
  int seen = 0;
  for (vision::ColorSpace space : {vision::ColorSpace::rgb, vision::ColorSpace::ycbcr}) {
    ColorMaskSettings s;
    s.color.space = space;
    for (const scenes::Scene& scene : scenes::standard_set()) {
      const scenes::SceneSpec& spec = scene.spec;
      ColorMaskCore core(s);
      const auto a = core.detect(scene.rgb);
      const auto b = core.detect(vision::rgb_to_ycbcr_ers7(scene.rgb));
      if (space == vision::ColorSpace::ycbcr) {
        expect_same(a, b, spec.name);  // RGB → YCbCr per pixel is what the frame conversion does
      } else {
        // YCbCr → RGB is not the inverse of RGB → YCbCr to the last bit (8-bit rounding), so
        // only the centre is compared.
        ASSERT_EQ(a.size(), b.size()) << spec.name;
        for (std::size_t i = 0; i < a.size(); ++i) {
          EXPECT_LT((a[i].centre_px - b[i].centre_px).norm(), 0.25) << spec.name;
        }
      }
      seen += static_cast<int>(a.size());
    }
  }
  EXPECT_GT(seen, 50);
}

}  // namespace
}  // namespace pawprint
