// SPDX-License-Identifier: Apache-2.0
#include "pawprint/color_mask/color_mask_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace pawprint::color_mask {

ColorMaskCore::ColorMaskCore(const ColorMaskSettings& settings)
    : settings_(settings), color_(vision::CompiledMarkColor::from(settings.color)) {
  const int k = settings.window_px;
  if (k < 1 || k > 63 || k % 2 == 0) {
    throw std::invalid_argument("window_px must be odd and in 1..63, got " + std::to_string(k));
  }
  if (!(settings.min_window_fill >= 0.0 && settings.min_window_fill <= 1.0)) {
    throw std::invalid_argument("min_window_fill must be in [0, 1]");
  }
  if (settings.min_pixel_count < 1) throw std::invalid_argument("min_pixel_count must be >= 1");
  if (settings.max_marks < 1) throw std::invalid_argument("max_marks must be >= 1");
  // The small epsilon keeps fill × k² that is an integer in exact arithmetic from rounding up.
  min_count_ = std::max(1, static_cast<int>(std::ceil(settings.min_window_fill * k * k - 1e-9)));
}

namespace {
// Number of 1 bytes in a row of 0/1 bytes. Eight bytes at a time: the byte-wise sums of up to 31
// words cannot overflow a byte, and one multiplication adds the eight bytes of the total.
int count_row(const std::uint8_t* m, int w) {
  int n = 0;
  int u = 0;
  while (u + 8 <= w) {
    std::uint64_t acc = 0;
    for (int i = 0; i < 31 && u + 8 <= w; ++i, u += 8) {
      std::uint64_t word;
      std::memcpy(&word, m + u, sizeof word);
      acc += word;
    }
    // Bytes of acc are <= 31 each, so their sum (<= 248) fits in the top byte.
    n += static_cast<int>((acc * 0x0101010101010101ull) >> 56);
  }
  for (; u < w; ++u) n += m[u];
  return n;
}
}  // namespace

ColorMaskCore::Window ColorMaskCore::best_window() {
  const int w = width_;
  const int h = height_;
  const int k = settings_.window_px;
  const int r = k / 2;
  std::fill(col_sum_.begin(), col_sum_.end(), std::uint16_t{0});
  // Only windows that reach min_count_ matter, so the search starts there: the result is the same
  // as "largest count, first in raster order, then compare with min_count_", but rows that cannot
  // beat the best so far are skipped, and a full window (k², unbeatable) ends the search.
  Window best;
  best.count = min_count_ - 1;
  const int full = k * k;
  int rows_sum = 0;  // accepted pixels in the k rows the vertical window covers
  std::uint16_t* __restrict cs = col_sum_.data();
  for (int v = 0; v < h + r && best.count < full; ++v) {
    if (v < h) {
      if (row_count_[v] > 0) {
        const std::uint8_t* m = mask_.data() + static_cast<std::size_t>(v) * w;
        for (int u = 0; u < w; ++u) cs[u] = static_cast<std::uint16_t>(cs[u] + (m[u] == 1));
      }
      rows_sum += row_count_[v];
    }
    if (v >= k) {
      const int o = v - k;
      if (row_count_[o] > 0) {
        const std::uint8_t* m = mask_.data() + static_cast<std::size_t>(o) * w;
        for (int u = 0; u < w; ++u) cs[u] = static_cast<std::uint16_t>(cs[u] - (m[u] == 1));
      }
      rows_sum -= row_count_[o];
    }
    const int c = v - r;  // the row of window centres that is now complete
    if (c < 0 || rows_sum <= best.count) continue;

    std::uint32_t* __restrict p = prefix_.data();
    p[0] = 0;
    for (int u = 0; u < w; ++u) p[u + 1] = p[u] + cs[u];
    std::uint32_t* __restrict win = win_.data();
    // Windows clipped on the left, unclipped, clipped on the right (pixels outside count 0).
    const int left_end = std::min(r, w);
    for (int u = 0; u < left_end; ++u) win[u] = p[std::min(u + r + 1, w)];
    for (int u = r; u < w - r; ++u) win[u] = p[u + r + 1] - p[u - r];
    for (int u = std::max(r, w - r); u < w; ++u) win[u] = p[w] - p[std::max(u - r, 0)];
    std::uint32_t top = 0;
    for (int u = 0; u < w; ++u) top = std::max(top, win[u]);
    if (static_cast<int>(top) > best.count) {
      int u = 0;
      while (win[u] != top) ++u;
      best = Window{static_cast<int>(top), u, c};
    }
  }
  return best;
}

void ColorMaskCore::grow(const Window& window, Detection& out) {
  // Scanline flood fill: each stack entry is a seed pixel; its whole horizontal run of available
  // pixels is taken at once, and the rows above and below are scanned over the run's extent
  // (widened by one for 8-connectivity) for new seeds.
  const int w = width_;
  const int h = height_;
  const int r = settings_.window_px / 2;
  std::uint8_t* m = mask_.data();
  stack_.clear();
  for (int v = std::max(0, window.v - r); v <= std::min(h - 1, window.v + r); ++v) {
    for (int u = std::max(0, window.u - r); u <= std::min(w - 1, window.u + r); ++u) {
      if (m[static_cast<std::size_t>(v) * w + u] == 1) stack_.push_back({u, v});
    }
  }
  std::int64_t sum_u = 0;
  std::int64_t sum_v = 0;
  std::int64_t count = 0;
  PixelBox box{w, h, -1, -1};
  while (!stack_.empty()) {
    const Pixel seed = stack_.back();
    stack_.pop_back();
    std::uint8_t* row = m + static_cast<std::size_t>(seed.v) * w;
    if (row[seed.u] != 1) continue;  // taken by an earlier run
    int a = seed.u;
    int b = seed.u;
    while (a > 0 && row[a - 1] == 1) --a;
    while (b < w - 1 && row[b + 1] == 1) ++b;
    for (int u = a; u <= b; ++u) row[u] = 2;
    run_first_[seed.v] = std::min(run_first_[seed.v], a);
    run_last_[seed.v] = std::max(run_last_[seed.v], b);
    const std::int64_t n = b - a + 1;
    sum_u += (static_cast<std::int64_t>(a) + b) * n / 2;
    sum_v += static_cast<std::int64_t>(seed.v) * n;
    count += n;
    row_count_[seed.v] -= static_cast<int>(n);
    box.u_min = std::min(box.u_min, a);
    box.u_max = std::max(box.u_max, b);
    box.v_min = std::min(box.v_min, seed.v);
    box.v_max = std::max(box.v_max, seed.v);
    const int lo = std::max(0, a - 1);
    const int hi = std::min(w - 1, b + 1);
    for (int nv : {seed.v - 1, seed.v + 1}) {
      if (nv < 0 || nv >= h) continue;
      const std::uint8_t* next = m + static_cast<std::size_t>(nv) * w;
      for (int u = lo; u <= hi; ++u) {
        // One seed per run of available pixels is enough.
        if (next[u] == 1 && (u == lo || next[u - 1] != 1)) stack_.push_back({u, nv});
      }
    }
  }
  const int k = settings_.window_px;
  out.centre_px = Eigen::Vector2d(static_cast<double>(sum_u) / static_cast<double>(count),
                                  static_cast<double>(sum_v) / static_cast<double>(count));
  out.box = box;
  out.pixel_count = static_cast<int>(count);
  out.score = window.count;
  out.confidence = static_cast<double>(window.count) / (k * k);
  out.shape.clear();
  // The outline: each row's first to last pixel of the region (a region with a gap in a row,
  // a concave one, gets the gap's pixels inside its outline). Rows reset for the next region.
  std::vector<int> first, last;
  for (int v = box.v_min; v <= box.v_max; ++v) {
    first.push_back(run_first_[v]);
    last.push_back(run_last_[v]);
    run_first_[v] = w;
    run_last_[v] = -1;
  }
  out.outline_px = outline_of_row_runs(box.v_min, first, last);
}

std::vector<Detection> ColorMaskCore::detect(const Image& image, Image* accepted_mask) {
  if (image.format == PixelFormat::mono8) {
    throw std::invalid_argument("color_mask needs an rgb8 or ycbcr_ers7 frame, got mono8");
  }
  std::vector<Detection> marks;
  if (image.empty()) {
    if (accepted_mask != nullptr) *accepted_mask = Image::make(0, 0, PixelFormat::mono8);
    return marks;
  }
  if (image.width != width_ || image.height != height_) {
    width_ = image.width;
    height_ = image.height;
    mask_.assign(static_cast<std::size_t>(width_) * height_, 0);
    row_count_.assign(height_, 0);
    run_first_.assign(height_, width_);
    run_last_.assign(height_, -1);
    col_sum_.assign(width_, 0);
    prefix_.assign(width_ + 1, 0);
    win_.assign(width_, 0);
  }
  // One vectorised pass over the frame's bytes (the colour test), then everything else works on
  // the one-byte-per-pixel mask.
  vision::classify_rows(image, 0, height_, color_, mask_.data());
  for (int v = 0; v < height_; ++v) {
    row_count_[v] = count_row(mask_.data() + static_cast<std::size_t>(v) * width_, width_);
  }
  Window best = best_window();
  if (accepted_mask != nullptr) {
    *accepted_mask = Image::make(width_, height_, PixelFormat::mono8);
    for (int v = 0; v < height_; ++v) {
      const std::uint8_t* m = mask_.data() + static_cast<std::size_t>(v) * width_;
      std::uint8_t* out = accepted_mask->row(v);
      for (int u = 0; u < width_; ++u) out[u] = m[u] ? 255 : 0;
    }
  }
  while (best.count >= min_count_) {
    Detection d;
    grow(best, d);
    if (d.pixel_count >= settings_.min_pixel_count) {
      marks.push_back(std::move(d));
      if (static_cast<int>(marks.size()) >= settings_.max_marks) break;
    }
    best = best_window();
  }
  return marks;
}

}  // namespace pawprint::color_mask
