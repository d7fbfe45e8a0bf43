// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/snapshot.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "pawprint/vision/image_io.hpp"

namespace pawprint::sim {

Image side_by_side(Simulator& sim, int third_width_px, int third_height_px) {
  const Image head = sim.render_head();
  const Image third = sim.render_third_person(third_width_px, third_height_px);
  const int scale = std::max(1, third.height / head.height);
  const int hw = head.width * scale;
  Image out =
      Image::make(hw + third.width, std::max(third.height, head.height * scale), PixelFormat::rgb8);
  for (int v = 0; v < head.height * scale; ++v)
    for (int u = 0; u < hw; ++u)
      std::memcpy(out.row(v) + 3 * u, head.row(v / scale) + 3 * (u / scale), 3);
  for (int v = 0; v < third.height; ++v)
    std::memcpy(out.row(v) + 3 * hw, third.row(v), static_cast<std::size_t>(third.width) * 3);
  return out;
}

void write_png(const std::filesystem::path& file, const Image& rgb) {
  vision::write_image(file, rgb);
}

}  // namespace pawprint::sim
