// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/mark_color.hpp"

#include "pawprint/core/enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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
void rgb_kernel(const u8* __restrict p, u8* __restrict out, int w, i16 r_min, i16 g_max, i16 b_max,
                i16 q_g, i16 q_b) {
  for (int u = 0; u < w; ++u) {
    const i16 r = p[3 * u];
    const i16 g = p[3 * u + 1];
    const i16 b = p[3 * u + 2];
    const u8 ok = static_cast<u8>((r >= r_min) & (g <= g_max) & (b <= b_max) &
                                  (static_cast<i16>(64 * g) <= static_cast<i16>(q_g * r)) &
                                  (static_cast<i16>(64 * b) <= static_cast<i16>(q_b * r)));
    out[u] = ok;
  }
}

// One call per block of rows: the bands of a row are planar, the rows follow each other at
// `stride`; the loop over a row is the vectorised one.
PAWPRINT_VISION_CLONES
void ycbcr_kernel(const u8* __restrict base, std::size_t stride, std::size_t band, int w, int rows,
                  u8* __restrict out, i16 y_min, i16 y_max, i16 cr_min, i16 q_s, i16 q_lo,
                  i16 q_hi) {
  for (int v = 0; v < rows; ++v) {
    const u8* __restrict y = base + v * stride;
    const u8* __restrict cr = y + band;
    const u8* __restrict cb = y + 2 * band;
    u8* __restrict o = out + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const i16 yy = y[u];
      const i16 crr = cr[u];
      const i16 cro = static_cast<i16>(crr - 128);
      const i16 cbo = static_cast<i16>(64 * (cb[u] - 128));
      const u8 ok = static_cast<u8>((yy >= y_min) & (yy <= y_max) & (crr >= cr_min) &
                                    (static_cast<i16>(64 * cro) >= static_cast<i16>(q_s * yy)) &
                                    (cbo >= static_cast<i16>(q_lo * cro)) &
                                    (cbo <= static_cast<i16>(q_hi * cro)));
      o[u] = ok;
    }
  }
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PAWPRINT_VISION_AVX2 1

// Hand-written AVX2 versions of the two kernels, 32 pixels per step. The ratio tests use
// maddubs (unsigned byte × signed byte, adjacent pairs summed into 16 bits), so they need the
// q values in the int8 range and, for YCbCr, |q| <= 64 (no 16-bit saturation); classify_rows
// checks that and otherwise uses the portable loops above. Both must give identical bytes
// (tested).
__attribute__((target("avx2"))) inline __m256i load_lanes(const u8* lo, const u8* hi) {
  return _mm256_inserti128_si256(
      _mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(lo))),
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(hi)), 1);
}

__attribute__((target("avx2"))) void rgb_kernel_avx2(const u8* __restrict p, u8* __restrict out,
                                                     int n, const CompiledMarkColor& c) {
  // In-lane de-interleave of 48 bytes (16 pixels) a|b|c into R, G, B: byte masks per source.
  const __m256i r_a = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(0, 3, 6, 9, 12, 15, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1));
  const __m256i r_b = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(-1, -1, -1, -1, -1, -1, 2, 5, 8, 11, 14, -1, -1, -1, -1, -1));
  const __m256i r_c = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 1, 4, 7, 10, 13));
  const __m256i g_a = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(1, 4, 7, 10, 13, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1));
  const __m256i g_b = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(-1, -1, -1, -1, -1, 0, 3, 6, 9, 12, 15, -1, -1, -1, -1, -1));
  const __m256i g_c = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 2, 5, 8, 11, 14));
  const __m256i b_a = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(2, 5, 8, 11, 14, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1));
  const __m256i b_b = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(-1, -1, -1, -1, -1, 1, 4, 7, 10, 13, -1, -1, -1, -1, -1, -1));
  const __m256i b_c = _mm256_broadcastsi128_si256(
      _mm_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 0, 3, 6, 9, 12, 15));
  const __m256i r_min = _mm256_set1_epi8(static_cast<char>(c.r_min));
  const __m256i g_max = _mm256_set1_epi8(static_cast<char>(c.g_max));
  const __m256i b_max = _mm256_set1_epi8(static_cast<char>(c.b_max));
  // (R, G) pairs × (q_g, -64) = q_g R - 64 G, which must be >= 0; the same for B.
  const __m256i w_g = _mm256_set1_epi16(static_cast<short>((c.q_g & 0xff) | (0xc0 << 8)));
  const __m256i w_b = _mm256_set1_epi16(static_cast<short>((c.q_b & 0xff) | (0xc0 << 8)));
  const __m256i one = _mm256_set1_epi8(1);
  const __m256i minus_one = _mm256_set1_epi8(-1);
  if (n < 32) {
    rgb_kernel(p, out, n, c.r_min, c.g_max, c.b_max, c.q_g, c.q_b);
    return;
  }
  // The last step overlaps the one before it (same bytes rewritten) instead of a scalar tail.
  for (int step = 0; step < n; step += 32) {
    const int u = std::min(step, n - 32);
    const u8* q = p + 3 * u;
    const __m256i a = load_lanes(q, q + 48);
    const __m256i b = load_lanes(q + 16, q + 64);
    const __m256i cc = load_lanes(q + 32, q + 80);
    const __m256i red =
        _mm256_or_si256(_mm256_or_si256(_mm256_shuffle_epi8(a, r_a), _mm256_shuffle_epi8(b, r_b)),
                        _mm256_shuffle_epi8(cc, r_c));
    const __m256i green =
        _mm256_or_si256(_mm256_or_si256(_mm256_shuffle_epi8(a, g_a), _mm256_shuffle_epi8(b, g_b)),
                        _mm256_shuffle_epi8(cc, g_c));
    const __m256i blue =
        _mm256_or_si256(_mm256_or_si256(_mm256_shuffle_epi8(a, b_a), _mm256_shuffle_epi8(b, b_b)),
                        _mm256_shuffle_epi8(cc, b_c));
    const __m256i abs_ok =
        _mm256_and_si256(_mm256_cmpeq_epi8(_mm256_max_epu8(red, r_min), red),
                         _mm256_and_si256(_mm256_cmpeq_epi8(_mm256_min_epu8(green, g_max), green),
                                          _mm256_cmpeq_epi8(_mm256_min_epu8(blue, b_max), blue)));
    const __m256i rg_lo = _mm256_maddubs_epi16(_mm256_unpacklo_epi8(red, green), w_g);
    const __m256i rg_hi = _mm256_maddubs_epi16(_mm256_unpackhi_epi8(red, green), w_g);
    const __m256i rb_lo = _mm256_maddubs_epi16(_mm256_unpacklo_epi8(red, blue), w_b);
    const __m256i rb_hi = _mm256_maddubs_epi16(_mm256_unpackhi_epi8(red, blue), w_b);
    // Negative where either ratio test fails; packs keeps the sign and the pixel order.
    const __m256i worst =
        _mm256_packs_epi16(_mm256_or_si256(rg_lo, rb_lo), _mm256_or_si256(rg_hi, rb_hi));
    const __m256i ratio_ok = _mm256_cmpgt_epi8(worst, minus_one);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + u),
                        _mm256_and_si256(_mm256_and_si256(abs_ok, ratio_ok), one));
  }
}

__attribute__((target("avx2"))) void ycbcr_kernel_avx2(const u8* __restrict base,
                                                       std::size_t stride, int w, int rows,
                                                       u8* __restrict out,
                                                       const CompiledMarkColor& c) {
  const __m256i y_min = _mm256_set1_epi8(static_cast<char>(c.y_min));
  const __m256i y_max = _mm256_set1_epi8(static_cast<char>(c.y_max));
  const __m256i cr_min = _mm256_set1_epi8(static_cast<char>(c.cr_min));
  // (Cb, Cr) pairs. Lower edge: 64 (Cb-128) - q_lo (Cr-128) >= 0, i.e.
  // 64 Cb - q_lo Cr >= 128 (64 - q_lo). Upper edge: q_hi Cr - 64 Cb >= 128 (q_hi - 64).
  const __m256i w_lo = _mm256_set1_epi16(static_cast<short>(64 | ((-c.q_lo) & 0xff) << 8));
  const __m256i w_hi = _mm256_set1_epi16(static_cast<short>(0xc0 | (c.q_hi & 0xff) << 8));
  const __m256i t_lo = _mm256_set1_epi16(static_cast<short>(128 * (64 - c.q_lo) - 1));
  const __m256i t_hi = _mm256_set1_epi16(static_cast<short>(128 * (c.q_hi - 64) - 1));
  // (Y, Cr) pairs. Saturation: 64 (Cr-128) >= q_s Y, i.e. 64 Cr - q_s Y >= 8192.
  const __m256i w_s = _mm256_set1_epi16(static_cast<short>(((-c.q_s) & 0xff) | (64 << 8)));
  const __m256i t_s = _mm256_set1_epi16(8191);
  const __m256i one = _mm256_set1_epi8(1);
  for (int v = 0; v < rows; ++v) {
    const u8* y = base + v * stride;
    const u8* cr = y + w;
    const u8* cb = y + 2 * w;
    u8* o = out + static_cast<std::size_t>(v) * w;
    if (w < 32) {
      ycbcr_kernel(y, stride, static_cast<std::size_t>(w), w, 1, o, c.y_min, c.y_max, c.cr_min,
                   c.q_s, c.q_lo, c.q_hi);
      continue;
    }
    for (int step = 0; step < w; step += 32) {
      const int u = std::min(step, w - 32);
      const __m256i yy = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(y + u));
      const __m256i rr = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cr + u));
      const __m256i bb = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cb + u));
      const __m256i byte_ok =
          _mm256_and_si256(_mm256_and_si256(_mm256_cmpeq_epi8(_mm256_max_epu8(yy, y_min), yy),
                                            _mm256_cmpeq_epi8(_mm256_min_epu8(yy, y_max), yy)),
                           _mm256_cmpeq_epi8(_mm256_max_epu8(rr, cr_min), rr));
      const __m256i pl = _mm256_unpacklo_epi8(bb, rr);
      const __m256i ph = _mm256_unpackhi_epi8(bb, rr);
      const __m256i ok_l =
          _mm256_and_si256(_mm256_cmpgt_epi16(_mm256_maddubs_epi16(pl, w_lo), t_lo),
                           _mm256_cmpgt_epi16(_mm256_maddubs_epi16(pl, w_hi), t_hi));
      const __m256i ok_h =
          _mm256_and_si256(_mm256_cmpgt_epi16(_mm256_maddubs_epi16(ph, w_lo), t_lo),
                           _mm256_cmpgt_epi16(_mm256_maddubs_epi16(ph, w_hi), t_hi));
      const __m256i sl = _mm256_unpacklo_epi8(yy, rr);
      const __m256i sh = _mm256_unpackhi_epi8(yy, rr);
      const __m256i sat_l = _mm256_cmpgt_epi16(_mm256_maddubs_epi16(sl, w_s), t_s);
      const __m256i sat_h = _mm256_cmpgt_epi16(_mm256_maddubs_epi16(sh, w_s), t_s);
      // -1 / 0 words → -1 / 0 bytes, in pixel order.
      const __m256i hue_ok =
          _mm256_packs_epi16(_mm256_and_si256(ok_l, sat_l), _mm256_and_si256(ok_h, sat_h));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(o + u),
                          _mm256_and_si256(_mm256_and_si256(byte_ok, hue_ok), one));
    }
  }
}

bool have_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}
#endif

}  // namespace

constexpr EnumName<ColorSpace> kColorSpaceNames[] = {
    {ColorSpace::automatic, "auto"}, {ColorSpace::rgb, "rgb"}, {ColorSpace::ycbcr, "ycbcr"}};

const char* color_space_name(ColorSpace space) {
  // The table's words are literals, so the view is NUL-terminated.
  return enum_name(kColorSpaceNames, space).data();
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
  c.q_s = q(color.ycbcr.min_cr_over_y);
  c.q_lo = q(color.ycbcr.min_cb_over_cr);
  c.q_hi = q(color.ycbcr.max_cb_over_cr);
  return c;
}

ColorSpace effective_space(ColorSpace space, PixelFormat format) {
  if (space != ColorSpace::automatic) return space;
  return format == PixelFormat::ycbcr_ers7 ? ColorSpace::ycbcr : ColorSpace::rgb;
}

namespace {

bool simd_rgb(const CompiledMarkColor& c) {
#ifdef PAWPRINT_VISION_AVX2
  return have_avx2() && c.q_g >= 0 && c.q_g <= 127 && c.q_b >= 0 && c.q_b <= 127;
#else
  (void)c;
  return false;
#endif
}

bool simd_ycbcr(const CompiledMarkColor& c) {
#ifdef PAWPRINT_VISION_AVX2
  return have_avx2() && c.q_lo >= -64 && c.q_lo <= 64 && c.q_hi >= -64 && c.q_hi <= 64 &&
         c.q_s >= 0 && c.q_s <= 127;
#else
  (void)c;
  return false;
#endif
}

void rgb_run(const u8* p, u8* out, int n, const CompiledMarkColor& c, bool simd) {
#ifdef PAWPRINT_VISION_AVX2
  if (simd && simd_rgb(c)) {
    rgb_kernel_avx2(p, out, n, c);
    return;
  }
#endif
  (void)simd;
  rgb_kernel(p, out, n, c.r_min, c.g_max, c.b_max, c.q_g, c.q_b);
}

void ycbcr_rows(const Image& image, int v0, int rows, const CompiledMarkColor& c, u8* out,
                bool simd) {
  const auto stride = static_cast<std::size_t>(image.stride);
#ifdef PAWPRINT_VISION_AVX2
  if (simd && simd_ycbcr(c)) {
    ycbcr_kernel_avx2(image.row(v0), stride, image.width, rows, out, c);
    return;
  }
#endif
  (void)simd;
  ycbcr_kernel(image.row(v0), stride, static_cast<std::size_t>(image.width), image.width, rows, out,
               c.y_min, c.y_max, c.cr_min, c.q_s, c.q_lo, c.q_hi);
}

void classify_row_impl(const Image& image, int v, const CompiledMarkColor& c, std::uint8_t* out,
                       bool simd) {
  const int w = image.width;
  const u8* row = image.row(v);
  const ColorSpace space = effective_space(c.space, image.format);
  if (image.format == PixelFormat::rgb8) {
    if (space == ColorSpace::rgb) {
      rgb_run(row, out, w, c, simd);
      return;
    }
    for (int u = 0; u < w; ++u) {
      const YCbCr p = rgb_to_ycbcr(row[3 * u], row[3 * u + 1], row[3 * u + 2]);
      out[u] = accept_ycbcr(p.y, p.cb, p.cr, c) ? 1 : 0;
    }
    return;
  }
  if (image.format == PixelFormat::ycbcr_ers7) {
    if (space == ColorSpace::ycbcr) {
      ycbcr_rows(image, v, 1, c, out, simd);
      return;
    }
    const u8* y = row;
    const u8* cr = row + w;
    const u8* cb = row + 2 * w;
    for (int u = 0; u < w; ++u) {
      const Rgb p = ycbcr_to_rgb(y[u], cb[u], cr[u]);
      out[u] = accept_rgb(p.r, p.g, p.b, c) ? 1 : 0;
    }
    return;
  }
  throw std::invalid_argument("mark colour test: mono8 frames carry no colour");
}

void classify_rows_impl(const Image& image, int v0, int v1, const CompiledMarkColor& c,
                        std::uint8_t* out, bool simd) {
  const int w = image.width;
  if (image.format == PixelFormat::mono8) {
    throw std::invalid_argument("mark colour test: mono8 frames carry no colour");
  }
  if (v1 <= v0 || w <= 0) return;
  const ColorSpace space = effective_space(c.space, image.format);
  if (image.format == PixelFormat::rgb8 && space == ColorSpace::rgb && image.stride == 3 * w) {
    rgb_run(image.row(v0), out, w * (v1 - v0), c, simd);
    return;
  }
  if (image.format == PixelFormat::ycbcr_ers7 && space == ColorSpace::ycbcr) {
    ycbcr_rows(image, v0, v1 - v0, c, out, simd);
    return;
  }
  for (int v = v0; v < v1; ++v) {
    classify_row_impl(image, v, c, out + static_cast<std::size_t>(v - v0) * w, simd);
  }
}

}  // namespace

void classify_row(const Image& image, int v, const CompiledMarkColor& c, std::uint8_t* out) {
  classify_row_impl(image, v, c, out, true);
}

void classify_rows(const Image& image, int v0, int v1, const CompiledMarkColor& c,
                   std::uint8_t* out) {
  classify_rows_impl(image, v0, v1, c, out, true);
}

namespace detail {
void classify_rows_portable(const Image& image, int v0, int v1, const CompiledMarkColor& c,
                            std::uint8_t* out) {
  classify_rows_impl(image, v0, v1, c, out, false);
}
const char* kernel_name(const CompiledMarkColor& c, PixelFormat format) {
  const bool rgb = effective_space(c.space, format) == ColorSpace::rgb;
  if (rgb && format == PixelFormat::rgb8) return simd_rgb(c) ? "avx2" : "portable";
  if (!rgb && format == PixelFormat::ycbcr_ers7) return simd_ycbcr(c) ? "avx2" : "portable";
  return "per-pixel conversion";
}
}  // namespace detail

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

void mark_color_params(SettingsSchema<MarkColor>& s) {
  s.choice(
      "color_space", &MarkColor::space,
      {{"auto", ColorSpace::automatic}, {"rgb", ColorSpace::rgb}, {"ycbcr", ColorSpace::ycbcr}},
      "threshold set: auto = the frame's own space; rgb / ycbcr = always that set "
      "(frames in the other space are converted pixel by pixel)");
  s.nested(&MarkColor::rgb, [](SettingsSchema<RgbThresholds>& rgb) {
    rgb.integer("r_min", &RgbThresholds::r_min, "RGB: minimum red (8-bit code value)")
        .range(0, 255);
    rgb.integer("g_max", &RgbThresholds::g_max, "RGB: maximum green (8-bit code value)")
        .range(0, 255);
    rgb.integer("b_max", &RgbThresholds::b_max, "RGB: maximum blue (8-bit code value)")
        .range(0, 255);
    rgb.number("max_g_over_r", &RgbThresholds::max_g_over_r,
               "RGB: maximum green/red ratio (steps of 1/64); below 1, so a light source bright in "
               "every channel never passes")
        .range(0.0, 0.9);
    rgb.number(
           "max_b_over_r", &RgbThresholds::max_b_over_r,
           "RGB: maximum blue/red ratio (steps of 1/64); below 1, so a light source never passes")
        .range(0.0, 0.9);
  });
  s.nested(&MarkColor::ycbcr, [](SettingsSchema<YCbCrThresholds>& ycc) {
    ycc.integer("y_min", &YCbCrThresholds::y_min, "YCbCr: minimum luma Y (8-bit)").range(0, 255);
    ycc.integer("y_max", &YCbCrThresholds::y_max,
                "YCbCr: maximum luma Y (8-bit); rejects light sources")
        .range(0, 255);
    ycc.integer("cr_min", &YCbCrThresholds::cr_min,
                "YCbCr: minimum Cr (8-bit, 128 = no chroma); above 128, so greys never pass")
        .range(129, 255);
    ycc.number("min_cr_over_y", &YCbCrThresholds::min_cr_over_y,
               "YCbCr: minimum saturation (Cr-128)/Y (steps of 1/64); lights, greys, wood and "
               "orange lie below it")
        .range(0.0, 1.9);
    ycc.number("min_cb_over_cr", &YCbCrThresholds::min_cb_over_cr,
               "YCbCr: lower edge of the hue wedge, (Cb-128)/(Cr-128) (steps of 1/64); orange lies "
               "below it")
        .range(-2.0, 2.0);
    ycc.number("max_cb_over_cr", &YCbCrThresholds::max_cb_over_cr,
               "YCbCr: upper edge of the hue wedge, (Cb-128)/(Cr-128) (steps of 1/64); pink lies "
               "above it")
        .range(-2.0, 2.0);
  });
  s.check([](const MarkColor& c) {
    if (c.ycbcr.min_cb_over_cr > c.ycbcr.max_cb_over_cr) {
      throw std::invalid_argument("min_cb_over_cr must not be greater than max_cb_over_cr");
    }
    if (c.ycbcr.y_min > c.ycbcr.y_max) {
      throw std::invalid_argument("y_min must not be greater than y_max");
    }
  });
}

}  // namespace pawprint::vision
