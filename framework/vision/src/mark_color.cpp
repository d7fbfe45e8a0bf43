// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/mark_color.hpp"

#include <cmath>
#include <stdexcept>

#include "pawprint/vision/color.hpp"

namespace pawprint::vision {

namespace {

using u8 = std::uint8_t;
using i16 = std::int16_t;

// The kernels are written so that GCC and Clang vectorise them: 16-bit lanes (every product fits,
// see the ranges enforced by the schema), branch-free '&' of the conditions, restrict pointers.
// The interleaved RGB loads need byte shuffles (SSSE3 and later) to vectorise, so on x86-64 a
// second clone of the RGB kernel is built for AVX2 and picked at load time.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__clang__)
#define PAWPRINT_VISION_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PAWPRINT_VISION_CLONES
#endif

PAWPRINT_VISION_CLONES
int rgb_kernel(const u8* __restrict p, u8* __restrict out, int w, i16 r_min, i16 g_max, i16 b_max,
               i16 q_g, i16 q_b) {
  int n = 0;
  for (int u = 0; u < w; ++u) {
    const i16 r = p[3 * u];
    const i16 g = p[3 * u + 1];
    const i16 b = p[3 * u + 2];
    const u8 ok = static_cast<u8>((r >= r_min) & (g <= g_max) & (b <= b_max) &
                                  (static_cast<i16>(64 * g) <= static_cast<i16>(q_g * r)) &
                                  (static_cast<i16>(64 * b) <= static_cast<i16>(q_b * r)));
    out[u] = ok;
    n += ok;
  }
  return n;
}

PAWPRINT_VISION_CLONES
int ycbcr_kernel(const u8* __restrict y, const u8* __restrict cr, const u8* __restrict cb,
                 u8* __restrict out, int w, i16 y_min, i16 y_max, i16 cr_min, i16 q_lo, i16 q_hi) {
  int n = 0;
  for (int u = 0; u < w; ++u) {
    const i16 yy = y[u];
    const i16 crr = cr[u];
    const i16 cro = static_cast<i16>(crr - 128);
    const i16 cbo = static_cast<i16>(64 * (cb[u] - 128));
    const u8 ok = static_cast<u8>((yy >= y_min) & (yy <= y_max) & (crr >= cr_min) &
                                  (cbo >= static_cast<i16>(q_lo * cro)) &
                                  (cbo <= static_cast<i16>(q_hi * cro)));
    out[u] = ok;
    n += ok;
  }
  return n;
}

}  // namespace

const char* color_space_name(ColorSpace space) {
  switch (space) {
    case ColorSpace::rgb:
      return "rgb";
    case ColorSpace::ycbcr:
      return "ycbcr";
    case ColorSpace::automatic:
      break;
  }
  return "auto";
}

std::int16_t ratio_q6(double x) { return static_cast<std::int16_t>(std::lround(64.0 * x)); }

CompiledMarkColor CompiledMarkColor::from(const MarkColor& color) {
  auto c8 = [](int x) { return static_cast<i16>(x < 0 ? 0 : (x > 255 ? 255 : x)); };
  auto q = [](double x) {
    // Keeps every product inside 16 bits whatever the caller passes (the schema enforces the
    // documented ranges already).
    const std::int16_t v = ratio_q6(x);
    return static_cast<i16>(v < -128 ? -128 : (v > 128 ? 128 : v));
  };
  CompiledMarkColor c{};
  c.space = color.space;
  c.r_min = c8(color.rgb.r_min);
  c.g_max = c8(color.rgb.g_max);
  c.b_max = c8(color.rgb.b_max);
  c.q_g = q(color.rgb.max_g_over_r);
  c.q_b = q(color.rgb.max_b_over_r);
  c.y_min = c8(color.ycbcr.y_min);
  c.y_max = c8(color.ycbcr.y_max);
  c.cr_min = c8(color.ycbcr.cr_min);
  c.q_lo = q(color.ycbcr.min_cb_over_cr);
  c.q_hi = q(color.ycbcr.max_cb_over_cr);
  return c;
}

ColorSpace effective_space(ColorSpace space, PixelFormat format) {
  if (space != ColorSpace::automatic) return space;
  return format == PixelFormat::ycbcr_ers7 ? ColorSpace::ycbcr : ColorSpace::rgb;
}

int classify_row(const Image& image, int v, const CompiledMarkColor& c, std::uint8_t* out) {
  const int w = image.width;
  const u8* row = image.row(v);
  const ColorSpace space = effective_space(c.space, image.format);
  if (image.format == PixelFormat::rgb8) {
    if (space == ColorSpace::rgb) {
      return rgb_kernel(row, out, w, c.r_min, c.g_max, c.b_max, c.q_g, c.q_b);
    }
    int n = 0;
    for (int u = 0; u < w; ++u) {
      const YCbCr p = rgb_to_ycbcr(row[3 * u], row[3 * u + 1], row[3 * u + 2]);
      out[u] = accept_ycbcr(p.y, p.cb, p.cr, c) ? 1 : 0;
      n += out[u];
    }
    return n;
  }
  if (image.format == PixelFormat::ycbcr_ers7) {
    const u8* y = row;
    const u8* cr = row + w;
    const u8* cb = row + 2 * w;
    if (space == ColorSpace::ycbcr) {
      return ycbcr_kernel(y, cr, cb, out, w, c.y_min, c.y_max, c.cr_min, c.q_lo, c.q_hi);
    }
    int n = 0;
    for (int u = 0; u < w; ++u) {
      const Rgb p = ycbcr_to_rgb(y[u], cb[u], cr[u]);
      out[u] = accept_rgb(p.r, p.g, p.b, c) ? 1 : 0;
      n += out[u];
    }
    return n;
  }
  throw std::invalid_argument("mark colour test: mono8 frames carry no colour");
}

Image classify(const Image& image, const MarkColor& color) {
  const CompiledMarkColor c = CompiledMarkColor::from(color);
  Image mask = Image::make(image.width, image.height, PixelFormat::mono8);
  for (int v = 0; v < image.height; ++v) {
    std::uint8_t* out = mask.row(v);
    classify_row(image, v, c, out);
    for (int u = 0; u < image.width; ++u) out[u] = out[u] ? 255 : 0;
  }
  return mask;
}

void add_mark_color_params(ParamSchema& schema, const MarkColor& d) {
  schema.choice("color_space", {"auto", "rgb", "ycbcr"}, color_space_name(d.space),
                "threshold set: auto = the frame's own space; rgb / ycbcr = always that set "
                "(frames in the other space are converted pixel by pixel)");
  schema.integer("r_min", d.rgb.r_min, "RGB: minimum red (8-bit code value)").range(0, 255);
  schema.integer("g_max", d.rgb.g_max, "RGB: maximum green (8-bit code value)").range(0, 255);
  schema.integer("b_max", d.rgb.b_max, "RGB: maximum blue (8-bit code value)").range(0, 255);
  schema
      .number("max_g_over_r", d.rgb.max_g_over_r,
              "RGB: maximum green/red ratio (steps of 1/64); below 1, so a light source bright in "
              "every channel never passes")
      .range(0.0, 0.9);
  schema
      .number(
          "max_b_over_r", d.rgb.max_b_over_r,
          "RGB: maximum blue/red ratio (steps of 1/64); below 1, so a light source never passes")
      .range(0.0, 0.9);
  schema.integer("y_min", d.ycbcr.y_min, "YCbCr: minimum luma Y (8-bit)").range(0, 255);
  schema.integer("y_max", d.ycbcr.y_max, "YCbCr: maximum luma Y (8-bit); rejects light sources")
      .range(0, 255);
  schema
      .integer("cr_min", d.ycbcr.cr_min,
               "YCbCr: minimum Cr (8-bit, 128 = no chroma); above 128, so greys never pass")
      .range(129, 255);
  schema
      .number("min_cb_over_cr", d.ycbcr.min_cb_over_cr,
              "YCbCr: lower edge of the hue wedge, (Cb-128)/(Cr-128) (steps of 1/64); orange lies "
              "below it")
      .range(-2.0, 2.0);
  schema
      .number("max_cb_over_cr", d.ycbcr.max_cb_over_cr,
              "YCbCr: upper edge of the hue wedge, (Cb-128)/(Cr-128) (steps of 1/64); pink lies "
              "above it")
      .range(-2.0, 2.0);
}

MarkColor mark_color_from_params(const ParamSet& p) {
  MarkColor c;
  const std::string& space = p.get_string("color_space");
  c.space = space == "rgb" ? ColorSpace::rgb
                           : (space == "ycbcr" ? ColorSpace::ycbcr : ColorSpace::automatic);
  c.rgb.r_min = static_cast<int>(p.get_int("r_min"));
  c.rgb.g_max = static_cast<int>(p.get_int("g_max"));
  c.rgb.b_max = static_cast<int>(p.get_int("b_max"));
  c.rgb.max_g_over_r = p.get_number("max_g_over_r");
  c.rgb.max_b_over_r = p.get_number("max_b_over_r");
  c.ycbcr.y_min = static_cast<int>(p.get_int("y_min"));
  c.ycbcr.y_max = static_cast<int>(p.get_int("y_max"));
  c.ycbcr.cr_min = static_cast<int>(p.get_int("cr_min"));
  c.ycbcr.min_cb_over_cr = p.get_number("min_cb_over_cr");
  c.ycbcr.max_cb_over_cr = p.get_number("max_cb_over_cr");
  if (c.ycbcr.min_cb_over_cr > c.ycbcr.max_cb_over_cr) {
    throw std::invalid_argument("min_cb_over_cr must not be greater than max_cb_over_cr");
  }
  if (c.ycbcr.y_min > c.ycbcr.y_max) {
    throw std::invalid_argument("y_min must not be greater than y_max");
  }
  return c;
}

}  // namespace pawprint::vision
