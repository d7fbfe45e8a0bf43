// SPDX-License-Identifier: Apache-2.0
#include "color_mask_core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pawprint::plugins::detection {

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

template <bool kFromMask>
ColorMaskCore::Window ColorMaskCore::best_window(const Image* image) {
  const int w = width_;
  const int h = height_;
  const int k = settings_.window_px;
  const int r = k / 2;
  std::fill(col_sum_.begin(), col_sum_.end(), std::uint16_t{0});
  // Only windows that reach min_count_ matter, so the search starts there: the result is the same
  // as "largest count, first in raster order, then compare with min_count_", but rows that cannot
  // beat the best so far are skipped.
  Window best;
  best.count = min_count_ - 1;
  int rows_sum = 0;  // accepted pixels in the k rows the vertical window covers
  std::uint16_t* __restrict cs = col_sum_.data();
  for (int v = 0; v < h + r; ++v) {
    if (v < h) {
      std::uint8_t* m = mask_.data() + static_cast<std::size_t>(v) * w;
      if constexpr (!kFromMask) row_count_[v] = vision::classify_row(*image, v, color_, m);
      if (row_count_[v] > 0) {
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
  const int w = width_;
  const int h = height_;
  const int r = settings_.window_px / 2;
  stack_.clear();
  std::uint8_t* m = mask_.data();
  for (int v = std::max(0, window.v - r); v <= std::min(h - 1, window.v + r); ++v) {
    for (int u = std::max(0, window.u - r); u <= std::min(w - 1, window.u + r); ++u) {
      const std::int32_t i = v * w + u;
      if (m[i] == 1) {
        m[i] = 2;
        stack_.push_back(i);
      }
    }
  }
  std::int64_t sum_u = 0;
  std::int64_t sum_v = 0;
  int count = 0;
  PixelBox box{w, h, -1, -1};
  while (!stack_.empty()) {
    const std::int32_t i = stack_.back();
    stack_.pop_back();
    const int v = i / w;
    const int u = i - v * w;
    sum_u += u;
    sum_v += v;
    ++count;
    --row_count_[v];
    box.u_min = std::min(box.u_min, u);
    box.u_max = std::max(box.u_max, u);
    box.v_min = std::min(box.v_min, v);
    box.v_max = std::max(box.v_max, v);
    for (int dv = -1; dv <= 1; ++dv) {
      const int nv = v + dv;
      if (nv < 0 || nv >= h) continue;
      for (int du = -1; du <= 1; ++du) {
        const int nu = u + du;
        if (nu < 0 || nu >= w) continue;
        const std::int32_t j = nv * w + nu;
        if (m[j] == 1) {
          m[j] = 2;
          stack_.push_back(j);
        }
      }
    }
  }
  const int k = settings_.window_px;
  out.centre_px =
      Eigen::Vector2d(static_cast<double>(sum_u) / count, static_cast<double>(sum_v) / count);
  out.box = box;
  out.pixel_count = count;
  out.score = window.count;
  out.confidence = static_cast<double>(window.count) / (k * k);
  out.shape.clear();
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
    col_sum_.assign(width_, 0);
    prefix_.assign(width_ + 1, 0);
    win_.assign(width_, 0);
  }
  Window best = best_window<false>(&image);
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
    best = best_window<true>(nullptr);
  }
  return marks;
}

}  // namespace pawprint::plugins::detection
