// SPDX-License-Identifier: Apache-2.0
// Pawprint's one colour model: ITU-R BT.601 YCbCr, full range (the JPEG/JFIF form), 8 bits per
// channel. The simulator writes it, the OPEN-R backend hands the camera bands over unchanged and
// every RGB <-> YCbCr conversion in Pawprint goes through these functions, so thresholds tuned in
// one place mean the same everywhere. See docs/detection.md "Colour model".
//
//   Y  =       0.299    R + 0.587    G + 0.114    B
//   Cb = 128 - 0.168736 R - 0.331264 G + 0.5      B
//   Cr = 128 + 0.5      R - 0.418688 G - 0.081312 B
//   R  = Y                      + 1.402    (Cr - 128)
//   G  = Y - 0.344136 (Cb - 128) - 0.714136 (Cr - 128)
//   B  = Y + 1.772    (Cb - 128)
//
// computed in 16-bit fixed point with round-half-up and clamped to [0, 255]. The fixed-point
// result differs from the exactly rounded real formula by at most 1 (tested over all 2^24 inputs).
#pragma once

#include <cstdint>

#include "pawprint/core/image.hpp"

namespace pawprint::vision {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

struct YCbCr {
  std::uint8_t y = 0;
  std::uint8_t cb = 128;
  std::uint8_t cr = 128;
};

namespace detail {
constexpr std::uint8_t clamp_u8(int x) {
  return static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
}
// Fixed-point coefficients, scaled by 2^16. Each chroma row sums to zero and the luma row to 2^16,
// so grey stays exactly grey (Cb = Cr = 128, Y = R = G = B).
constexpr int kYr = 19595, kYg = 38470, kYb = 7471;
constexpr int kCbR = -11058, kCbG = -21710, kCbB = 32768;
constexpr int kCrR = 32768, kCrG = -27439, kCrB = -5329;
constexpr int kRcr = 91881, kGcb = -22554, kGcr = -46802, kBcb = 116130;
constexpr int kHalf = 1 << 15;
// A positive bias keeps every intermediate non-negative so that >> is a floor division.
constexpr int kBias = 512 << 16;
}  // namespace detail

/// Luma of an RGB pixel (BT.601).
constexpr std::uint8_t luma(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return static_cast<std::uint8_t>(
      (detail::kYr * r + detail::kYg * g + detail::kYb * b + detail::kHalf) >> 16);
}

/// Cr of an RGB pixel (BT.601 full range, 128 = no chroma).
constexpr std::uint8_t chroma_red(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return detail::clamp_u8(
      ((detail::kCrR * r + detail::kCrG * g + detail::kCrB * b + detail::kHalf + detail::kBias) >>
       16) -
      512 + 128);
}

/// Cb of an RGB pixel (BT.601 full range, 128 = no chroma).
constexpr std::uint8_t chroma_blue(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return detail::clamp_u8(
      ((detail::kCbR * r + detail::kCbG * g + detail::kCbB * b + detail::kHalf + detail::kBias) >>
       16) -
      512 + 128);
}

constexpr YCbCr rgb_to_ycbcr(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return YCbCr{luma(r, g, b), chroma_blue(r, g, b), chroma_red(r, g, b)};
}

constexpr Rgb ycbcr_to_rgb(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  const int yy = (y << 16) + detail::kHalf + detail::kBias;
  const int cbo = cb - 128;
  const int cro = cr - 128;
  return Rgb{detail::clamp_u8(((yy + detail::kRcr * cro) >> 16) - 512),
             detail::clamp_u8(((yy + detail::kGcb * cbo + detail::kGcr * cro) >> 16) - 512),
             detail::clamp_u8(((yy + detail::kBcb * cbo) >> 16) - 512)};
}

/// chroma_red() / luma() of n interleaved RGB pixels (vectorised; identical to the per-pixel
/// functions).
void chroma_red_row(const std::uint8_t* rgb, std::uint8_t* out, int n);
void luma_row(const std::uint8_t* rgb, std::uint8_t* out, int n);

/// Converts a whole rgb8 image to the ERS-7 band layout (PixelFormat::ycbcr_ers7).
/// Throws std::invalid_argument for any other input format.
Image rgb_to_ycbcr_ers7(const Image& rgb);

/// Converts a ycbcr_ers7 image to rgb8. Throws std::invalid_argument for any other input format.
Image ycbcr_ers7_to_rgb(const Image& ycbcr);

/// Any supported format to rgb8: rgb8 is copied, ycbcr_ers7 converted, mono8 replicated to grey.
Image to_rgb8(const Image& image);

}  // namespace pawprint::vision
