// SPDX-License-Identifier: Apache-2.0
#include "reference_color_mask.hpp"

#include <cmath>
#include <queue>

#include "pawprint/vision/color.hpp"

namespace pawprint::reference {

bool accepts(const Image& image, int u, int v, const vision::MarkColor& color) {
  const std::uint8_t* row = image.row(v);
  const int w = image.width;
  int r, g, b, y, cb, cr;
  if (image.format == PixelFormat::rgb8) {
    r = row[3 * u];
    g = row[3 * u + 1];
    b = row[3 * u + 2];
    const vision::YCbCr c = vision::rgb_to_ycbcr(r, g, b);
    y = c.y;
    cb = c.cb;
    cr = c.cr;
  } else {
    y = row[u];
    cr = row[w + u];
    cb = row[2 * w + u];
    const vision::Rgb c = vision::ycbcr_to_rgb(y, cb, cr);
    r = c.r;
    g = c.g;
    b = c.b;
  }
  bool use_rgb = image.format == PixelFormat::rgb8;
  if (color.space == vision::ColorSpace::rgb) use_rgb = true;
  if (color.space == vision::ColorSpace::ycbcr) use_rgb = false;
  auto q = [](double x) { return static_cast<int>(std::lround(64.0 * x)); };
  if (use_rgb) {
    const vision::RgbThresholds& t = color.rgb;
    return r >= t.r_min && g <= t.g_max && b <= t.b_max && 64 * g <= q(t.max_g_over_r) * r &&
           64 * b <= q(t.max_b_over_r) * r;
  }
  const vision::YCbCrThresholds& t = color.ycbcr;
  return y >= t.y_min && y <= t.y_max && cr >= t.cr_min &&
         64 * (cr - 128) >= q(t.min_cr_over_y) * y &&
         64 * (cb - 128) >= q(t.min_cb_over_cr) * (cr - 128) &&
         64 * (cb - 128) <= q(t.max_cb_over_cr) * (cr - 128);
}

std::vector<Detection> color_mask(const Image& image, const color_mask::ColorMaskSettings& s,
                                  std::vector<std::uint8_t>* accepted) {
  const int w = image.width;
  const int h = image.height;
  const int k = s.window_px;
  const int r = k / 2;
  const int min_count = std::max(1, static_cast<int>(std::ceil(s.min_window_fill * k * k - 1e-9)));
  std::vector<std::uint8_t> left(static_cast<std::size_t>(w) * h, 0);  // accepted, not yet used
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) left[v * w + u] = accepts(image, u, v, s.color) ? 1 : 0;
  }
  if (accepted != nullptr) *accepted = left;
  std::vector<Detection> out;
  for (;;) {
    int best = -1, best_u = -1, best_v = -1;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        int count = 0;
        for (int y = v - r; y <= v + r; ++y) {
          for (int x = u - r; x <= u + r; ++x) {
            if (x >= 0 && x < w && y >= 0 && y < h) count += left[y * w + x];
          }
        }
        if (count > best) {
          best = count;
          best_u = u;
          best_v = v;
        }
      }
    }
    if (best < min_count) break;
    std::queue<std::pair<int, int>> todo;
    for (int y = best_v - r; y <= best_v + r; ++y) {
      for (int x = best_u - r; x <= best_u + r; ++x) {
        if (x >= 0 && x < w && y >= 0 && y < h && left[y * w + x]) {
          left[y * w + x] = 0;
          todo.emplace(x, y);
        }
      }
    }
    long long su = 0, sv = 0;
    int n = 0;
    PixelBox box{w, h, -1, -1};
    while (!todo.empty()) {
      const auto [x, y] = todo.front();
      todo.pop();
      su += x;
      sv += y;
      ++n;
      box.u_min = std::min(box.u_min, x);
      box.u_max = std::max(box.u_max, x);
      box.v_min = std::min(box.v_min, y);
      box.v_max = std::max(box.v_max, y);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && nx < w && ny >= 0 && ny < h && left[ny * w + nx]) {
            left[ny * w + nx] = 0;
            todo.emplace(nx, ny);
          }
        }
      }
    }
    if (n >= s.min_pixel_count) {
      Detection d;
      d.centre_px = {static_cast<double>(su) / n, static_cast<double>(sv) / n};
      d.box = box;
      d.pixel_count = n;
      d.score = best;
      d.confidence = static_cast<double>(best) / (k * k);
      out.push_back(d);
      if (static_cast<int>(out.size()) >= s.max_marks) break;
    }
  }
  return out;
}

}  // namespace pawprint::reference
