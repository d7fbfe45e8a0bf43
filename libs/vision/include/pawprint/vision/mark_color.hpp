// SPDX-License-Identifier: Apache-2.0
// The pixel test "is this pixel the mark's red?", shared by the detection plugins.
//
// Two threshold sets, one per colour space, so that a frame is tested in the space it arrived in
// (the ERS-7's YCbCr frames are never converted as a whole):
//
//   RGB:    R >= r_min  and  G <= g_max  and  B <= b_max
//           and  64 G <= q(max_g_over_r) R  and  64 B <= q(max_b_over_r) R
//   YCbCr:  y_min <= Y <= y_max  and  Cr >= cr_min  and  64 (Cr-128) >= q(min_cr_over_y) Y
//           and  q(min_cb_over_cr) (Cr-128) <= 64 (Cb-128) <= q(max_cb_over_cr) (Cr-128)
//
// with q(x) = round(64 x): ratios act in steps of 1/64. The ratio tests make both tests
// independent of the light level (every term scales with it); max_g_over_r < 1 means that a pixel
// bright in every channel (a light source, a white reflection) never passes, whatever r_min is.
// In YCbCr, min_cr_over_y is the saturation (chroma against luma: a light source or a grey has
// almost none) and the pair min/max_cb_over_cr a wedge of hue around the red direction (red has
// Cb below 128 and Cr well above it; orange has a much lower Cb, pink a higher one). cr_min > 128
// and y_min are floors against noise in dark pixels, y_max rejects whatever is brighter than a red
// mark can be. The defaults of the two sets accept the same boundary pixels of a red mark on a
// grey floor (those more than about 60% covered), so RGB and YCbCr frames give the same centres.
#pragma once

#include <cstdint>
#include <string>

#include "pawprint/core/image.hpp"
#include "pawprint/core/params.hpp"
#include "pawprint/core/settings_schema.hpp"

namespace pawprint::vision {

/// Which threshold set is applied. `automatic`: the frame's own space (RGB thresholds on rgb8
/// frames, YCbCr thresholds on ycbcr_ers7 frames). `rgb` / `ycbcr`: always that set; frames in the
/// other space are converted pixel by pixel as they are tested (see color.hpp).
enum class ColorSpace : std::uint8_t { automatic, rgb, ycbcr };
const char* color_space_name(ColorSpace space);  ///< "auto", "rgb", "ycbcr"

/// Thresholds on 8-bit R, G, B. Defaults: a red mark from dim to bright light.
struct RgbThresholds {
  int r_min = 40;
  int g_max = 120;
  int b_max = 120;
  double max_g_over_r = 0.40;
  double max_b_over_r = 0.40;
};

/// Thresholds on 8-bit Y, Cb, Cr (BT.601 full range, 128 = no chroma).
struct YCbCrThresholds {
  int y_min = 16;
  int y_max = 170;
  int cr_min = 136;
  double min_cr_over_y = 0.50;
  double min_cb_over_cr = -0.80;
  double max_cb_over_cr = 0.00;
};

struct MarkColor {
  ColorSpace space = ColorSpace::automatic;
  RgbThresholds rgb;
  YCbCrThresholds ycbcr;
};

/// The thresholds in the integer form the pixel tests use.
struct CompiledMarkColor {
  ColorSpace space = ColorSpace::automatic;
  std::int16_t r_min, g_max, b_max, q_g, q_b;          // RGB
  std::int16_t y_min, y_max, cr_min, q_s, q_lo, q_hi;  // YCbCr
  static CompiledMarkColor from(const MarkColor& color);
};

/// round(64 x) as used by the ratio tests.
std::int16_t ratio_q6(double x);

inline bool accept_rgb(int r, int g, int b, const CompiledMarkColor& c) {
  return r >= c.r_min && g <= c.g_max && b <= c.b_max && 64 * g <= c.q_g * r && 64 * b <= c.q_b * r;
}

inline bool accept_ycbcr(int y, int cb, int cr, const CompiledMarkColor& c) {
  const int cro = cr - 128;
  const int cbo = 64 * (cb - 128);
  return y >= c.y_min && y <= c.y_max && cr >= c.cr_min && 64 * cro >= c.q_s * y &&
         cbo >= c.q_lo * cro && cbo <= c.q_hi * cro;
}

/// The space actually used for a frame of `format` (resolves `automatic`).
ColorSpace effective_space(ColorSpace space, PixelFormat format);

/// Tests every pixel of image row `v` (rgb8 or ycbcr_ers7), writing 1 (accepted) or 0 to
/// out[0 .. width-1]. Throws std::invalid_argument for mono8. The same-space cases are vectorised
/// loops; the cross-space cases convert per pixel.
void classify_row(const Image& image, int v, const CompiledMarkColor& color, std::uint8_t* out);

/// Tests rows v0 .. v1-1 of `image` and writes 1/0 per pixel to out, packed (width bytes per row,
/// row v0 first). When the image rows are packed (stride = 3 width) this is one vectorised loop
/// over the whole block, which matters for narrow frames: 208 pixels is only a few vector steps.
void classify_rows(const Image& image, int v0, int v1, const CompiledMarkColor& color,
                   std::uint8_t* out);

namespace detail {
/// classify_rows restricted to the portable loops (the tests compare both paths).
void classify_rows_portable(const Image& image, int v0, int v1, const CompiledMarkColor& color,
                            std::uint8_t* out);
/// Which path classify_rows takes for `color` on `format` on this CPU: "avx2" (hand-written
/// kernels, x86-64 with AVX2 and the ratios within their int8 range), "portable" (loops the
/// compiler vectorises) or "per-pixel conversion" (thresholds of the other colour space).
const char* kernel_name(const CompiledMarkColor& color, PixelFormat format);
}  // namespace detail

/// The whole accepted-pixel mask as mono8 (255 accepted, 0 not).
Image classify(const Image& image, const MarkColor& color);

/// Binds the threshold parameters (keys: color_space, r_min, g_max, b_max, max_g_over_r,
/// max_b_over_r, y_min, y_max, cr_min, min_cr_over_y, min_cb_over_cr, max_cb_over_cr) to a
/// MarkColor; for a plugin's settings member: `s.nested(&Settings::color, mark_color_params)`
/// (defaults: the member's, so a plugin changes them in its struct). Filling throws
/// std::invalid_argument (with the key names) when min_cb_over_cr > max_cb_over_cr or
/// y_min > y_max; a plugin turns that into a PluginError.
void mark_color_params(SettingsSchema<MarkColor>& schema);

}  // namespace pawprint::vision
