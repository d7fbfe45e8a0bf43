// SPDX-License-Identifier: Apache-2.0
// pawprint_vision: colour model, mark colour test, raw frame files, image I/O, Mat views, overlay.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "pawprint/core/detector.hpp"
#include "pawprint/vision/color.hpp"
#include "pawprint/vision/cv_view.hpp"
#include "pawprint/vision/frame_file.hpp"
#include "pawprint/vision/image_io.hpp"
#include "pawprint/vision/mark_color.hpp"
#include "pawprint/vision/overlay.hpp"
#include "pawprint/vision/region_hue.hpp"

namespace pawprint::vision {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path dir =
      fs::temp_directory_path() / ("pawprint_test_detection_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

Image gradient_rgb(int w, int h) {
  Image im = Image::make(w, h, PixelFormat::rgb8);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      im.row(v)[3 * u] = static_cast<std::uint8_t>((u * 37 + v * 11) & 255);
      im.row(v)[3 * u + 1] = static_cast<std::uint8_t>((u * 5 + v * 91) & 255);
      im.row(v)[3 * u + 2] = static_cast<std::uint8_t>((u * v + 7) & 255);
    }
  }
  return im;
}

// The fixed-point model against the real-valued BT.601 full-range formulas, over every colour.
TEST(ColorModel, ForwardWithinOneOfTheExactFormulaForAllColours) {
  int worst = 0;
  long differ = 0;
  for (int r = 0; r < 256; ++r) {
    for (int g = 0; g < 256; ++g) {
      for (int b = 0; b < 256; ++b) {
        const YCbCr c = rgb_to_ycbcr(r, g, b);
        const double y = 0.299 * r + 0.587 * g + 0.114 * b;
        const double cb = 128 - 0.168736 * r - 0.331264 * g + 0.5 * b;
        const double cr = 128 + 0.5 * r - 0.418688 * g - 0.081312 * b;
        auto q = [](double x) { return std::clamp(std::lround(x), 0L, 255L); };
        const int e = std::max({std::abs(c.y - static_cast<int>(q(y))),
                                std::abs(c.cb - static_cast<int>(q(cb))),
                                std::abs(c.cr - static_cast<int>(q(cr)))});
        worst = std::max(worst, e);
        differ += e != 0;
      }
    }
  }
  EXPECT_LE(worst, 1);
  EXPECT_LT(differ, 1L << 16) << "more than 0.4% of colours off by one";
}

TEST(ColorModel, AgreesWithOpenCvYCrCb) {
  // OpenCV's COLOR_RGB2YCrCb is the same full-range BT.601 model (its own rounding).
  cv::Mat rgb(256, 256, CV_8UC3);
  int worst = 0;
  for (int b = 0; b < 256; b += 5) {
    for (int r = 0; r < 256; ++r) {
      for (int g = 0; g < 256; ++g) rgb.at<cv::Vec3b>(r, g) = cv::Vec3b(r, g, b);
    }
    cv::Mat ycrcb;
    cv::cvtColor(rgb, ycrcb, cv::COLOR_RGB2YCrCb);
    for (int r = 0; r < 256; ++r) {
      for (int g = 0; g < 256; ++g) {
        const YCbCr c = rgb_to_ycbcr(r, g, b);
        const cv::Vec3b o = ycrcb.at<cv::Vec3b>(r, g);
        worst =
            std::max({worst, std::abs(c.y - o[0]), std::abs(c.cr - o[1]), std::abs(c.cb - o[2])});
      }
    }
  }
  EXPECT_LE(worst, 1);
}

TEST(ColorModel, GreyStaysGreyAndRoundTripIsClose) {
  for (int x = 0; x < 256; ++x) {
    const YCbCr c = rgb_to_ycbcr(x, x, x);
    EXPECT_EQ(c.y, x);
    EXPECT_EQ(c.cb, 128);
    EXPECT_EQ(c.cr, 128);
    const Rgb back = ycbcr_to_rgb(c.y, c.cb, c.cr);
    EXPECT_EQ(back.r, x);
    EXPECT_EQ(back.g, x);
    EXPECT_EQ(back.b, x);
  }
  int worst = 0;
  for (int r = 0; r < 256; r += 3) {
    for (int g = 0; g < 256; g += 3) {
      for (int b = 0; b < 256; b += 3) {
        const YCbCr c = rgb_to_ycbcr(r, g, b);
        const Rgb back = ycbcr_to_rgb(c.y, c.cb, c.cr);
        worst = std::max({worst, std::abs(back.r - r), std::abs(back.g - g), std::abs(back.b - b)});
      }
    }
  }
  EXPECT_LE(worst, 3) << "8-bit quantisation of Y, Cb, Cr costs at most a few code values";
}

TEST(ColorModel, InverseMatchesTheExactFormula) {
  int worst = 0;
  for (int y = 0; y < 256; y += 3) {
    for (int cb = 0; cb < 256; cb += 3) {
      for (int cr = 0; cr < 256; cr += 3) {
        const Rgb c = ycbcr_to_rgb(y, cb, cr);
        auto q = [](double x) { return static_cast<int>(std::clamp(std::lround(x), 0L, 255L)); };
        worst = std::max({worst, std::abs(c.r - q(y + 1.402 * (cr - 128))),
                          std::abs(c.g - q(y - 0.344136 * (cb - 128) - 0.714136 * (cr - 128))),
                          std::abs(c.b - q(y + 1.772 * (cb - 128)))});
      }
    }
  }
  EXPECT_LE(worst, 1);
}

TEST(ColorModel, RowFunctionsEqualThePixelFunctions) {
  std::vector<std::uint8_t> rgb(3 * 4099);
  std::mt19937 rng(3);
  for (auto& b : rgb) b = static_cast<std::uint8_t>(rng() & 255);
  std::vector<std::uint8_t> cr(4099), y(4099);
  chroma_red_row(rgb.data(), cr.data(), 4099);
  luma_row(rgb.data(), y.data(), 4099);
  for (int u = 0; u < 4099; ++u) {
    ASSERT_EQ(cr[u], chroma_red(rgb[3 * u], rgb[3 * u + 1], rgb[3 * u + 2])) << u;
    ASSERT_EQ(y[u], luma(rgb[3 * u], rgb[3 * u + 1], rgb[3 * u + 2])) << u;
  }
}

TEST(ColorModel, WholeImageConversionUsesTheBandLayout) {
  const Image rgb = gradient_rgb(13, 7);
  const Image ycc = rgb_to_ycbcr_ers7(rgb);
  ASSERT_EQ(ycc.format, PixelFormat::ycbcr_ers7);
  ASSERT_EQ(ycc.width, 13);
  for (int v = 0; v < 7; ++v) {
    for (int u = 0; u < 13; ++u) {
      const std::uint8_t* p = rgb.row(v) + 3 * u;
      const YCbCr c = rgb_to_ycbcr(p[0], p[1], p[2]);
      EXPECT_EQ(ycc.row(v)[u], c.y);
      EXPECT_EQ(ycc.row(v)[13 + u], c.cr) << "band 1 is Cr (OPEN-R order Y, Cr, Cb)";
      EXPECT_EQ(ycc.row(v)[26 + u], c.cb);
    }
  }
  const Image back = ycbcr_ers7_to_rgb(ycc);
  EXPECT_EQ(back.format, PixelFormat::rgb8);
  EXPECT_THROW(rgb_to_ycbcr_ers7(ycc), std::invalid_argument);
  EXPECT_THROW(ycbcr_ers7_to_rgb(rgb), std::invalid_argument);
}

TEST(MarkColor, DefaultsSeparateTheColoursTheyAreMeantTo) {
  const CompiledMarkColor c = CompiledMarkColor::from(MarkColor{});
  struct Case {
    Rgb rgb;
    bool red;
    const char* what;
  };
  const Case cases[] = {
      {{200, 30, 30}, true, "red mark"},
      {{90, 14, 14}, true, "red mark, dim light"},
      {{255, 39, 39}, true, "red mark, bright light"},
      {{255, 255, 255}, false, "white light"},
      {{255, 235, 225}, false, "warm light"},
      {{235, 130, 20}, false, "orange"},
      {{106, 59, 9}, false, "orange, dim"},
      {{255, 105, 180}, false, "pink"},
      {{115, 47, 81}, false, "pink, dim"},
      {{128, 128, 128}, false, "grey"},
      {{170, 118, 66}, false, "wood"},
      {{77, 53, 30}, false, "wood, dim"},
      {{55, 135, 65}, false, "green"},
      {{10, 2, 2}, false, "nearly black"},
  };
  for (const Case& k : cases) {
    EXPECT_EQ(accept_rgb(k.rgb.r, k.rgb.g, k.rgb.b, c), k.red) << "RGB: " << k.what;
    const YCbCr y = rgb_to_ycbcr(k.rgb.r, k.rgb.g, k.rgb.b);
    EXPECT_EQ(accept_ycbcr(y.y, y.cb, y.cr, c), k.red) << "YCbCr: " << k.what;
  }
}

TEST(MarkColor, NoPixelBrightInEveryChannelEverPassesWithinTheSchemaRanges) {
  // The loosest settings the schema allows: ratios at their maximum 0.9, no absolute limits.
  MarkColor loose;
  loose.rgb = {0, 255, 255, 0.9, 0.9};
  loose.ycbcr = {0, 255, 129, 0.0, -2.0, 2.0};
  const CompiledMarkColor c = CompiledMarkColor::from(loose);
  long tested = 0;
  for (int r = 0; r < 256; ++r) {
    // Green or blue within 9% of red: white, warm and cool lights, greys.
    for (int g = std::max(1, static_cast<int>(std::ceil(0.91 * r))); g < 256; ++g) {
      for (int b : {0, r / 2, r, 255}) {
        ASSERT_FALSE(accept_rgb(r, g, b, c)) << r << "," << g << "," << b;
        ASSERT_FALSE(accept_rgb(r, b, g, c)) << r << "," << b << "," << g;
        ++tested;
      }
    }
  }
  EXPECT_GT(tested, 10000);
  // Without chroma (every grey, however bright) YCbCr never passes either: cr_min >= 129.
  for (int y = 0; y < 256; ++y) EXPECT_FALSE(accept_ycbcr(y, 128, 128, c));
}

TEST(MarkColor, RowClassificationEqualsThePixelTestInEverySpaceCombination) {
  const Image rgb = gradient_rgb(211, 9);  // odd width: vector loop tails
  const Image ycc = rgb_to_ycbcr_ers7(rgb);
  MarkColor loose;  // accept a good fraction of the gradient so both outcomes occur
  loose.rgb = {40, 200, 200, 0.8, 0.8};
  loose.ycbcr = {0, 255, 132, 0.1, -2.0, 2.0};
  for (ColorSpace space : {ColorSpace::automatic, ColorSpace::rgb, ColorSpace::ycbcr}) {
    loose.space = space;
    const CompiledMarkColor c = CompiledMarkColor::from(loose);
    for (const Image* im : {&rgb, &ycc}) {
      std::vector<std::uint8_t> out(im->width);
      int accepted_total = 0;
      for (int v = 0; v < im->height; ++v) {
        classify_row(*im, v, c, out.data());
        int n = 0;
        for (std::uint8_t x : out) n += x;
        int expect_n = 0;
        for (int u = 0; u < im->width; ++u) {
          bool expect = false;
          const bool is_rgb = im->format == PixelFormat::rgb8;
          const std::uint8_t* row = im->row(v);
          Rgb p = is_rgb ? Rgb{row[3 * u], row[3 * u + 1], row[3 * u + 2]}
                         : ycbcr_to_rgb(row[u], row[2 * im->width + u], row[im->width + u]);
          YCbCr q = is_rgb ? rgb_to_ycbcr(p.r, p.g, p.b)
                           : YCbCr{row[u], row[2 * im->width + u], row[im->width + u]};
          const ColorSpace eff = effective_space(space, im->format);
          expect = eff == ColorSpace::rgb ? accept_rgb(p.r, p.g, p.b, c)
                                          : accept_ycbcr(q.y, q.cb, q.cr, c);
          ASSERT_EQ(out[u], expect ? 1 : 0) << "u=" << u << " v=" << v;
          expect_n += expect;
        }
        EXPECT_EQ(n, expect_n);
        accepted_total += n;
      }
      EXPECT_GT(accepted_total, 0);
      EXPECT_LT(accepted_total, im->width * im->height);
    }
  }
  // The block form agrees with the row form.
  for (ColorSpace space : {ColorSpace::automatic, ColorSpace::rgb, ColorSpace::ycbcr}) {
    loose.space = space;
    const CompiledMarkColor c = CompiledMarkColor::from(loose);
    for (const Image* im : {&rgb, &ycc}) {
      std::vector<std::uint8_t> block(static_cast<std::size_t>(im->width) * 7), row(im->width);
      classify_rows(*im, 2, 9, c, block.data());
      for (int v = 2; v < 9; ++v) {
        classify_row(*im, v, c, row.data());
        for (int u = 0; u < im->width; ++u) ASSERT_EQ(block[(v - 2) * im->width + u], row[u]);
      }
    }
  }
  Image mono = Image::make(4, 4, PixelFormat::mono8);
  std::vector<std::uint8_t> out(4);
  EXPECT_THROW(classify_row(mono, 0, CompiledMarkColor::from(MarkColor{}), out.data()),
               std::invalid_argument);
}

// The hand-written AVX2 kernels (where the CPU has them) against the portable loops, on random
// pixels and random thresholds, including ratios outside the range the AVX2 path accepts.
TEST(MarkColor, SimdAndPortableKernelsAgree) {
  std::mt19937 rng(7);
  auto u8 = [&] { return static_cast<int>(rng() & 255); };
  std::uniform_real_distribution<double> ratio(-2.0, 2.0), pos_ratio(0.0, 2.0);
  bool simd_seen = false;
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 300);
    const int h = 1 + static_cast<int>(rng() % 5);
    Image rgb = Image::make(w, h, PixelFormat::rgb8);
    for (auto& b : rgb.data) b = static_cast<std::uint8_t>(u8());
    // Some pixels near typical thresholds, so that both outcomes are common.
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; u += 3) {
        rgb.row(v)[3 * u] = static_cast<std::uint8_t>(150 + rng() % 100);
        rgb.row(v)[3 * u + 1] = static_cast<std::uint8_t>(rng() % 90);
      }
    }
    const Image ycc = rgb_to_ycbcr_ers7(rgb);
    MarkColor mc;
    mc.rgb = {u8(), u8(), u8(), pos_ratio(rng), pos_ratio(rng)};
    const double a = ratio(rng), b = ratio(rng);
    int y0 = u8(), y1 = u8();
    mc.ycbcr = {std::min(y0, y1), std::max(y0, y1), 129 + static_cast<int>(rng() % 127),
                pos_ratio(rng),   std::min(a, b),   std::max(a, b)};
    if (trial % 4 == 0) mc = MarkColor{};
    const CompiledMarkColor c = CompiledMarkColor::from(mc);
    for (const Image* im : {static_cast<const Image*>(&rgb), &ycc}) {
      simd_seen |= std::string(detail::kernel_name(c, im->format)) == "avx2";
      std::vector<std::uint8_t> fast(static_cast<std::size_t>(w) * h), slow(fast.size());
      classify_rows(*im, 0, h, c, fast.data());
      detail::classify_rows_portable(*im, 0, h, c, slow.data());
      ASSERT_EQ(fast, slow) << "trial " << trial << " " << w << "x" << h << " "
                            << detail::kernel_name(c, im->format);
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          const std::uint8_t* row = im->row(v);
          const bool want = im->format == PixelFormat::rgb8
                                ? accept_rgb(row[3 * u], row[3 * u + 1], row[3 * u + 2], c)
                                : accept_ycbcr(row[u], row[2 * w + u], row[w + u], c);
          ASSERT_EQ(fast[v * w + u], want ? 1 : 0) << "trial " << trial << " u=" << u;
        }
      }
    }
  }
  if (!simd_seen)
    GTEST_SKIP() << "no AVX2 on this CPU (or a sanitizer build): only the portable path ran";
}

TEST(FrameFile, RoundTripKeepsPixelsAndMetadata) {
  for (PixelFormat f : {PixelFormat::rgb8, PixelFormat::ycbcr_ers7, PixelFormat::mono8}) {
    CameraFrame frame;
    frame.image = Image::make(17, 5, f);
    for (std::size_t i = 0; i < frame.image.data.size(); ++i)
      frame.image.data[i] = static_cast<std::uint8_t>(i * 7);
    frame.timestamp_s = 12.625;
    frame.sequence = 0x0102030405060708ull;
    frame.head = {-0.25, 0.5, 0.125};
    const std::vector<std::uint8_t> bytes = encode_frame(frame);
    ASSERT_EQ(bytes.size(),
              kFrameHeaderBytes + 5u * static_cast<std::size_t>(f == PixelFormat::mono8 ? 17 : 51));
    // Spot-check the documented layout.
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 8), "PAWFRAME");
    EXPECT_EQ(bytes[8], 1);
    EXPECT_EQ(bytes[9], 0);
    EXPECT_EQ(bytes[10], 64);
    EXPECT_EQ(bytes[12], 17);
    EXPECT_EQ(bytes[14], 5);
    EXPECT_EQ(bytes[16], static_cast<int>(f));
    EXPECT_EQ(bytes[24], 0x08);
    EXPECT_EQ(bytes[31], 0x01);
    const CameraFrame back = decode_frame(bytes.data(), bytes.size());
    EXPECT_EQ(back.image.format, f);
    EXPECT_EQ(back.image.width, 17);
    EXPECT_EQ(back.image.height, 5);
    for (int v = 0; v < 5; ++v) {
      for (int i = 0; i < row_bytes(f, 17); ++i)
        ASSERT_EQ(back.image.row(v)[i], frame.image.row(v)[i]);
    }
    EXPECT_EQ(back.timestamp_s, 12.625);
    EXPECT_EQ(back.sequence, frame.sequence);
    EXPECT_EQ(back.head.tilt_rad, -0.25);
    EXPECT_EQ(back.head.pan_rad, 0.5);
    EXPECT_EQ(back.head.nod_rad, 0.125);
  }
}

TEST(FrameFile, PaddedStrideIsDroppedOnWrite) {
  CameraFrame frame;
  frame.image.width = 3;
  frame.image.height = 2;
  frame.image.stride = 16;
  frame.image.format = PixelFormat::rgb8;
  frame.image.data.assign(32, 0xEE);
  for (int i = 0; i < 9; ++i) frame.image.data[i] = static_cast<std::uint8_t>(i);
  for (int i = 0; i < 9; ++i) frame.image.data[16 + i] = static_cast<std::uint8_t>(100 + i);
  const auto bytes = encode_frame(frame);
  ASSERT_EQ(bytes.size(), 64u + 18u);
  EXPECT_EQ(bytes[64 + 8], 8);
  EXPECT_EQ(bytes[64 + 9], 100);
}

TEST(FrameFile, RejectsDamagedFilesWithAReason) {
  CameraFrame frame;
  frame.image = Image::make(8, 4, PixelFormat::ycbcr_ers7);
  const std::vector<std::uint8_t> good = encode_frame(frame);
  auto expect_error = [](std::vector<std::uint8_t> bytes, const std::string& fragment) {
    try {
      decode_frame(bytes.data(), bytes.size(), "f.pawframe");
      ADD_FAILURE() << "accepted a damaged frame (" << fragment << ")";
    } catch (const FrameFileError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("f.pawframe"), std::string::npos) << e.what();
    }
  };
  expect_error({good.begin(), good.begin() + 20}, "too short");
  auto bad = good;
  bad[0] = 'X';
  expect_error(bad, "magic");
  bad = good;
  bad[8] = 2;
  expect_error(bad, "version");
  bad = good;
  bad[16] = 7;
  expect_error(bad, "pixel format");
  bad = good;
  bad[12] = 0;
  expect_error(bad, "size");
  bad = good;
  bad.pop_back();
  expect_error(bad, "bytes");
  bad = good;
  bad.push_back(0);
  expect_error(bad, "bytes");
  bad = good;
  bad[20] = 9;
  expect_error(bad, "row_bytes");
}

TEST(FrameFile, LaterHeaderFieldsAreSkipped) {
  CameraFrame frame;
  frame.image = Image::make(2, 2, PixelFormat::mono8);
  frame.image.data = {1, 2, 3, 4};
  std::vector<std::uint8_t> bytes = encode_frame(frame);
  bytes[10] = 72;  // header_bytes: 8 bytes of fields this version does not know
  bytes.insert(bytes.begin() + 64, 8, 0xAB);
  const CameraFrame back = decode_frame(bytes.data(), bytes.size());
  EXPECT_EQ(back.image.data, (std::vector<std::uint8_t>{1, 2, 3, 4}));
}

TEST(ImageIo, PngAndRawFramesReadBack) {
  const fs::path dir = temp_dir();
  const Image rgb = gradient_rgb(31, 17);
  write_image(dir / "a.png", rgb);
  const CameraFrame png = read_frame(dir / "a.png");
  ASSERT_EQ(png.image.format, PixelFormat::rgb8);
  EXPECT_EQ(png.image.width, 31);
  EXPECT_EQ(png.image.height, 17);
  for (int v = 0; v < 17; ++v) {
    for (int i = 0; i < 93; ++i)
      ASSERT_EQ(png.image.row(v)[i], rgb.row(v)[i]) << "PNG is lossless, RGB order kept";
  }
  const Image ycc = rgb_to_ycbcr_ers7(rgb);
  write_image(dir / "b.pawframe", ycc);
  // Recognised by magic, not by name.
  fs::copy_file(dir / "b.pawframe", dir / "b.bin", fs::copy_options::overwrite_existing);
  const CameraFrame raw = read_frame(dir / "b.bin");
  EXPECT_EQ(raw.image.format, PixelFormat::ycbcr_ers7);
  EXPECT_EQ(raw.image.data, ycc.data);
  write_image(dir / "c.jpg", rgb);
  EXPECT_EQ(read_frame(dir / "c.jpg").image.format, PixelFormat::rgb8);
  write_image(dir / "m.png", classify(rgb, MarkColor{}));
  EXPECT_EQ(read_frame(dir / "m.png").image.format, PixelFormat::rgb8);
  EXPECT_THROW(read_frame(dir / "missing.png"), ImageIoError);
  {
    std::ofstream junk(dir / "junk.png");
    junk << "not an image";
  }
  EXPECT_THROW(read_frame(dir / "junk.png"), ImageIoError);
  EXPECT_THROW(write_image(dir / "x.unknown_ext", rgb), ImageIoError);
  fs::remove_all(dir);
}

TEST(CvView, ViewsShareTheBytes) {
  Image rgb = gradient_rgb(10, 6);
  cv::Mat m = as_mat(rgb);
  ASSERT_EQ(m.type(), CV_8UC3);
  EXPECT_EQ(m.data, rgb.data.data());
  m.at<cv::Vec3b>(2, 3) = cv::Vec3b(1, 2, 3);
  EXPECT_EQ(rgb.row(2)[9], 1);
  EXPECT_EQ(rgb.row(2)[10], 2);
  const Image ycc = rgb_to_ycbcr_ers7(rgb);
  const cv::Mat cr = band(ycc, Band::cr);
  ASSERT_EQ(cr.cols, 10);
  ASSERT_EQ(cr.rows, 6);
  EXPECT_EQ(cr.step, static_cast<std::size_t>(ycc.stride));
  EXPECT_EQ(cr.at<std::uint8_t>(4, 7), ycc.row(4)[10 + 7]);
  EXPECT_EQ(band(ycc, Band::cb).at<std::uint8_t>(5, 9), ycc.row(5)[20 + 9]);
  EXPECT_THROW(band(rgb, Band::y), std::invalid_argument);
  const cv::Mat bgr = to_bgr(rgb);
  EXPECT_EQ(bgr.at<cv::Vec3b>(2, 3), cv::Vec3b(3, 2, 1));
  const Image again = image_from_bgr(bgr);
  EXPECT_EQ(again.data, rgb.data);
}

TEST(Overlay, DrawsAtTheCentreOnAnEnlargedCopy) {
  const Image ycc = rgb_to_ycbcr_ers7(Image::make(40, 30, PixelFormat::rgb8));
  Detection d;
  d.centre_px = {20.0, 10.0};
  d.box = {15, 5, 25, 15};
  d.pixel_count = 100;
  d.confidence = 0.9;
  const Image out = draw_detections(ycc, {d}, 3);
  ASSERT_EQ(out.format, PixelFormat::rgb8);
  ASSERT_EQ(out.width, 120);
  ASSERT_EQ(out.height, 90);
  // The cross is drawn at ((20 + 0.5) 3 - 0.5, (10 + 0.5) 3 - 0.5) = (61, 31).
  const std::uint8_t* p = out.row(31) + 3 * 61;
  EXPECT_GT(p[0] + p[1] + p[2], 0);
  // Far from anything drawn the frame stays black.
  const std::uint8_t* q = out.row(80) + 3 * 110;
  EXPECT_EQ(q[0] + q[1] + q[2], 0);
}

// The hue of a region against OpenCV's own RGB -> HSV (float, hue in degrees): a 20 x 20 square of
// reds scattered from -12° to +12° on a blue-grey floor, with an orange rim the camera would blend
// in (left out), a few grey pixels (too pale: left out) and noise.
TEST(RegionHue, IsTheMedianHueOfTheColouredPixelsOffTheRimAsOpenCvMeasuresIt) {
  Image image = Image::make(64, 48, PixelFormat::rgb8);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> g_or_b(0, 50);
  const auto set = [&](int u, int v, int r, int g, int b) {
    image.row(v)[3 * u] = static_cast<std::uint8_t>(r);
    image.row(v)[3 * u + 1] = static_cast<std::uint8_t>(g);
    image.row(v)[3 * u + 2] = static_cast<std::uint8_t>(b);
  };
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u) set(u, v, 110, 120, 130);
  const int u0 = 20, v0 = 10, n = 20;
  for (int v = v0; v < v0 + n; ++v) {
    for (int u = u0; u < u0 + n; ++u) {
      const bool rim = u == u0 || v == v0 || u == u0 + n - 1 || v == v0 + n - 1;
      if (rim) {
        set(u, v, 230, 120, 30);  // orange, 27°
      } else if ((u + v) % 17 == 0) {
        set(u, v, 200, 190, 185);  // saturation 0.075
      } else {
        set(u, v, 220, g_or_b(rng), g_or_b(rng));
      }
    }
  }
  const std::vector<Eigen::Vector2d> outline{{u0 - 0.5, v0 - 0.5},
                                             {u0 + n - 0.5, v0 - 0.5},
                                             {u0 + n - 0.5, v0 + n - 0.5},
                                             {u0 - 0.5, v0 + n - 0.5}};
  // The expectation: OpenCV's hue of every pixel off the rim with saturation >= 0.25.
  cv::Mat rgb(image.height, image.width, CV_8UC3, image.data.data(), image.stride);
  cv::Mat as_float, hsv;
  rgb.convertTo(as_float, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(as_float, hsv, cv::COLOR_RGB2HSV);
  std::vector<double> offsets;
  for (int v = v0 + 1; v < v0 + n - 1; ++v) {
    for (int u = u0 + 1; u < u0 + n - 1; ++u) {
      const cv::Vec3f h = hsv.at<cv::Vec3f>(v, u);
      if (h[1] < 0.25f) continue;
      offsets.push_back(h[0] > 180.0f ? h[0] - 360.0 : h[0]);
    }
  }
  std::sort(offsets.begin(), offsets.end());
  const RegionHue got = region_hue(image, outline, {29.5, 19.5}, 0.0, 0.25);
  ASSERT_EQ(got.pixels, static_cast<int>(offsets.size()));
  EXPECT_LT(got.pixels, 18 * 18);  // the grey pixels were left out
  EXPECT_NEAR(got.offset_deg, offsets[offsets.size() / 2], 0.01);
  EXPECT_LT(std::abs(got.offset_deg), 3.0);  // the orange rim did not pull it
  // Measured against another reference hue: the same hue, offset by it.
  EXPECT_NEAR(region_hue(image, outline, {}, 30.0, 0.25).offset_deg, got.offset_deg - 30.0, 0.01);
  // The ERS-7's YCbCr layout: the same pixels converted back, hues within a degree or two.
  const RegionHue from_ycbcr = region_hue(rgb_to_ycbcr_ers7(image), outline, {}, 0.0, 0.25);
  EXPECT_NEAR(from_ycbcr.pixels, got.pixels, 3);
  EXPECT_NEAR(from_ycbcr.offset_deg, got.offset_deg, 2.0);

  // Without an outline: the 3 x 3 pixels at the centre, here the rim's orange corner (3 of them
  // inside the region's orange corner, the rest grey floor: too pale).
  const RegionHue corner = region_hue(image, {}, {u0, v0}, 0.0, 0.25);
  EXPECT_EQ(corner.pixels, 3 + 1);  // the rim's 3 orange pixels and one red one off it
  // A region one pixel thin has no pixel off its rim: all of it counts.
  const std::vector<Eigen::Vector2d> row_of_rim{{u0 - 0.5, v0 - 0.5},
                                                {u0 + n - 0.5, v0 - 0.5},
                                                {u0 + n - 0.5, v0 + 0.5},
                                                {u0 - 0.5, v0 + 0.5}};
  const RegionHue thin = region_hue(image, row_of_rim, {}, 0.0, 0.25);
  EXPECT_EQ(thin.pixels, n);
  EXPECT_NEAR(thin.offset_deg, 60.0 * 90.0 / 200.0, 1e-9);  // orange (230, 120, 30): 27°
  EXPECT_THROW(region_hue(Image::make(4, 4, PixelFormat::mono8), outline, {}, 0.0, 0.25),
               std::invalid_argument);
}

}  // namespace
}  // namespace pawprint::vision
