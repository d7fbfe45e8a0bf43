// SPDX-License-Identifier: Apache-2.0
// The colour-mask detector without the plugin shell (so it can be tested and benchmarked on its
// own). The algorithm, from the origin report's "virtual mask" (its §2.2; docs/background.md §8):
//
//  1. Every pixel is tested against the mark colour (vision/mark_color.hpp), in the frame's own
//     colour space unless told otherwise.
//  2. A k×k window (k = window_px, odd, r = k/2) is centred on every pixel (u, v) of the frame; its
//     count is the number of accepted pixels in [u-r, u+r] × [v-r, v+r] ∩ frame. The best window is
//     the one with the largest count, the first in raster order (smallest v, then smallest u) among
//     equals. Counts come from running sums (per-column sums over the last k rows, then a prefix
//     sum along the row), fused with step 1 in one pass over the frame: the cost does not depend
//     on k.
//  3. If the best count is below ceil(min_window_fill k²) there is no (further) mark.
//  4. The mark is every accepted pixel 8-connected to an accepted pixel inside the best window.
//     Its centre is the mean of their pixel coordinates (sub-pixel), its box their bounds, its
//     pixel_count their number; score = the best window's count (the report's "amount of red"),
//     confidence = score / k². A region smaller than min_pixel_count is dropped.
//  5. The region's pixels are removed and steps 2–4 repeat on what is left (from the stored mask,
//     no second colour test) until max_marks marks are found or no window is good enough. Marks
//     come out best first (scores never increase).
#pragma once

#include <cstdint>
#include <vector>

#include "pawprint/core/detector.hpp"
#include "pawprint/core/image.hpp"
#include "pawprint/vision/mark_color.hpp"

namespace pawprint::color_mask {

struct ColorMaskSettings {
  int window_px = 9;             ///< k, odd, 1..63
  double min_window_fill = 0.4;  ///< fraction of the k² window that must be accepted pixels
  int min_pixel_count = 20;      ///< smallest mark region kept
  int max_marks = 4;             ///< at most this many marks per frame
  vision::MarkColor color;
};

class ColorMaskCore {
 public:
  /// Throws std::invalid_argument for settings outside the documented ranges.
  explicit ColorMaskCore(const ColorMaskSettings& settings);

  /// Steps 1–5 on an rgb8 or ycbcr_ers7 image. Throws std::invalid_argument for mono8.
  /// `accepted_mask`, if not null, becomes the mono8 result of step 1 (255 = accepted).
  std::vector<Detection> detect(const Image& image, Image* accepted_mask = nullptr);

  const ColorMaskSettings& settings() const { return settings_; }
  /// ceil(min_window_fill k²), at least 1: the smallest count a best window may have.
  int min_window_count() const { return min_count_; }

 private:
  struct Window {
    int count = 0;
    int u = -1;
    int v = -1;
  };
  struct Pixel {
    int u;
    int v;
  };
  Window best_window();
  void grow(const Window& window, Detection& out);

  ColorMaskSettings settings_;
  vision::CompiledMarkColor color_;
  int min_count_ = 1;
  int width_ = 0;
  int height_ = 0;
  // Scratch, reused from frame to frame.
  std::vector<std::uint8_t> mask_;  // 0 rejected, 1 accepted, 2 accepted and already in a mark
  std::vector<int> row_count_;      // pixels with mask value 1 per row
  std::vector<int> run_first_, run_last_;  // grow(): the region's first and last pixel per row
  std::vector<std::uint16_t> col_sum_;
  std::vector<std::uint32_t> prefix_;
  std::vector<std::uint32_t> win_;
  std::vector<Pixel> stack_;
};

}  // namespace pawprint::color_mask
