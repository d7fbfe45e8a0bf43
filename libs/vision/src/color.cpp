// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/color.hpp"

#include <stdexcept>

namespace pawprint::vision {

// Vectorised by the compiler (-O3; the interleaved loads need SSSE3 or later, hence the AVX2 clone
// on x86-64). 32-bit arithmetic: the same expressions as the constexpr per-pixel functions.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__clang__)
#define PAWPRINT_COLOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PAWPRINT_COLOR_CLONES
#endif

PAWPRINT_COLOR_CLONES
void chroma_red_row(const std::uint8_t* __restrict rgb, std::uint8_t* __restrict out, int n) {
  for (int u = 0; u < n; ++u) {
    const int x = ((detail::kCrR * rgb[3 * u] + detail::kCrG * rgb[3 * u + 1] +
                    detail::kCrB * rgb[3 * u + 2] + detail::kHalf + detail::kBias) >>
                   16) -
                  512 + 128;
    out[u] = static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
  }
}

PAWPRINT_COLOR_CLONES
void luma_row(const std::uint8_t* __restrict rgb, std::uint8_t* __restrict out, int n) {
  for (int u = 0; u < n; ++u) {
    out[u] = static_cast<std::uint8_t>((detail::kYr * rgb[3 * u] + detail::kYg * rgb[3 * u + 1] +
                                        detail::kYb * rgb[3 * u + 2] + detail::kHalf) >>
                                       16);
  }
}

Image rgb_to_ycbcr_ers7(const Image& rgb) {
  if (rgb.format != PixelFormat::rgb8) {
    throw std::invalid_argument("rgb_to_ycbcr_ers7: the input must be rgb8");
  }
  Image out = Image::make(rgb.width, rgb.height, PixelFormat::ycbcr_ers7);
  const int w = rgb.width;
  for (int v = 0; v < rgb.height; ++v) {
    const std::uint8_t* p = rgb.row(v);
    std::uint8_t* y = out.row(v);
    std::uint8_t* cr = y + w;
    std::uint8_t* cb = y + 2 * w;
    for (int u = 0; u < w; ++u) {
      const YCbCr c = rgb_to_ycbcr(p[3 * u], p[3 * u + 1], p[3 * u + 2]);
      y[u] = c.y;
      cr[u] = c.cr;
      cb[u] = c.cb;
    }
  }
  return out;
}

Image ycbcr_ers7_to_rgb(const Image& ycbcr) {
  if (ycbcr.format != PixelFormat::ycbcr_ers7) {
    throw std::invalid_argument("ycbcr_ers7_to_rgb: the input must be ycbcr_ers7");
  }
  Image out = Image::make(ycbcr.width, ycbcr.height, PixelFormat::rgb8);
  const int w = ycbcr.width;
  for (int v = 0; v < ycbcr.height; ++v) {
    const std::uint8_t* y = ycbcr.row(v);
    const std::uint8_t* cr = y + w;
    const std::uint8_t* cb = y + 2 * w;
    std::uint8_t* p = out.row(v);
    for (int u = 0; u < w; ++u) {
      const Rgb c = ycbcr_to_rgb(y[u], cb[u], cr[u]);
      p[3 * u] = c.r;
      p[3 * u + 1] = c.g;
      p[3 * u + 2] = c.b;
    }
  }
  return out;
}

Image to_rgb8(const Image& image) {
  switch (image.format) {
    case PixelFormat::rgb8:
      return image;
    case PixelFormat::ycbcr_ers7:
      return ycbcr_ers7_to_rgb(image);
    case PixelFormat::mono8:
      break;
  }
  Image out = Image::make(image.width, image.height, PixelFormat::rgb8);
  for (int v = 0; v < image.height; ++v) {
    const std::uint8_t* m = image.row(v);
    std::uint8_t* p = out.row(v);
    for (int u = 0; u < image.width; ++u) p[3 * u] = p[3 * u + 1] = p[3 * u + 2] = m[u];
  }
  return out;
}

}  // namespace pawprint::vision
