// SPDX-License-Identifier: Apache-2.0
#include "snapshot.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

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
  if (rgb.format != PixelFormat::rgb8) throw std::runtime_error("write_png: needs an RGB8 image");
  cv::Mat bgr(rgb.height, rgb.width, CV_8UC3);
  for (int v = 0; v < rgb.height; ++v)
    for (int u = 0; u < rgb.width; ++u) {
      const std::uint8_t* p = rgb.row(v) + 3 * u;
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(p[2], p[1], p[0]);
    }
  if (!cv::imwrite(file.string(), bgr)) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace pawprint::sim
