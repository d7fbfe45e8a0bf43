// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "pawprint/vision/color.hpp"
#include "pawprint/vision/cv_view.hpp"

namespace pawprint::vision {

Image draw_detections(const Image& frame, const std::vector<Detection>& detections, int scale) {
  if (scale < 1 || scale > 16) throw std::invalid_argument("draw_detections: scale must be 1..16");
  const Image rgb = to_rgb8(frame);
  Image out = Image::make(rgb.width * scale, rgb.height * scale, PixelFormat::rgb8);
  if (rgb.empty()) return out;
  cv::Mat dst = as_mat(out);
  cv::resize(as_mat(rgb), dst, dst.size(), 0, 0, cv::INTER_NEAREST);

  // Drawing in 1/16 px (shift 4) keeps the sub-pixel centre where it belongs.
  constexpr int kShift = 4;
  constexpr double kOne = 1 << kShift;
  auto to_fixed = [&](double x) {
    return static_cast<int>(std::lround(((x + 0.5) * scale - 0.5) * kOne));
  };
  const int thickness = std::max(1, scale / 2);
  for (std::size_t i = detections.size(); i-- > 0;) {  // best drawn last, on top
    const Detection& d = detections[i];
    const cv::Scalar colour = i == 0 ? cv::Scalar(0, 255, 0) : cv::Scalar(255, 220, 0);  // R, G, B
    if (d.box.u_max >= d.box.u_min && d.box.v_max >= d.box.v_min) {
      // The box's outer edge: pixel u_min starts at u_min - 0.5.
      const cv::Point p0(to_fixed(d.box.u_min - 0.5), to_fixed(d.box.v_min - 0.5));
      const cv::Point p1(to_fixed(d.box.u_max + 0.5), to_fixed(d.box.v_max + 0.5));
      cv::rectangle(dst, p0, p1, colour, thickness, cv::LINE_8, kShift);
    }
    const cv::Point c(to_fixed(d.centre_px.x()), to_fixed(d.centre_px.y()));
    const int arm = static_cast<int>(std::max(3, 3 * scale) * kOne);
    cv::line(dst, c - cv::Point(arm, 0), c + cv::Point(arm, 0), cv::Scalar(0, 160, 255), thickness,
             cv::LINE_8, kShift);
    cv::line(dst, c - cv::Point(0, arm), c + cv::Point(0, arm), cv::Scalar(0, 160, 255), thickness,
             cv::LINE_8, kShift);
    char label[64];
    std::snprintf(label, sizeof label, "#%zu %s %.2f", i + 1,
                  d.shape.empty() ? "mark" : d.shape.c_str(), d.confidence);
    const int tx =
        std::clamp(static_cast<int>((d.box.u_min) * scale), 0, std::max(0, out.width - 40));
    const int ty = std::clamp(static_cast<int>((d.box.v_min - 1) * scale), 10, out.height - 1);
    cv::putText(dst, label, cv::Point(tx, ty), cv::FONT_HERSHEY_PLAIN, 0.6 + 0.3 * (scale - 1),
                colour, 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace pawprint::vision
