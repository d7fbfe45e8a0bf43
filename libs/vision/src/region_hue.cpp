// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/region_hue.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "pawprint/vision/color.hpp"

namespace pawprint::vision {

namespace {

// HSV hue in degrees [0, 360) and saturation of one pixel; saturation 0 for black.
void hue_and_saturation(int r, int g, int b, double& hue_deg, double& saturation) {
  const int hi = std::max({r, g, b});
  const int lo = std::min({r, g, b});
  const int span = hi - lo;
  saturation = hi > 0 ? static_cast<double>(span) / hi : 0.0;
  if (span == 0) {
    hue_deg = 0.0;
    return;
  }
  double h = 0.0;
  if (hi == r) {
    h = static_cast<double>(g - b) / span;
  } else if (hi == g) {
    h = 2.0 + static_cast<double>(b - r) / span;
  } else {
    h = 4.0 + static_cast<double>(r - g) / span;
  }
  hue_deg = std::fmod(60.0 * h + 360.0, 360.0);
}

double wrap_deg(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

}  // namespace

RegionHue region_hue(const Image& image, const std::vector<Eigen::Vector2d>& outline_px,
                     const Eigen::Vector2d& centre_px, double reference_hue_deg,
                     double min_saturation) {
  if (image.format == PixelFormat::mono8) {
    throw std::invalid_argument("region_hue: a mono8 image has no hue");
  }
  // The pixels to sample, as a mask over the box [u0, u1] x [v0, v1] (clipped to the image).
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
  cv::Mat1b inside;
  if (outline_px.size() >= 3) {
    double x_lo = outline_px[0].x(), x_hi = x_lo, y_lo = outline_px[0].y(), y_hi = y_lo;
    for (const Eigen::Vector2d& p : outline_px) {
      x_lo = std::min(x_lo, p.x());
      x_hi = std::max(x_hi, p.x());
      y_lo = std::min(y_lo, p.y());
      y_hi = std::max(y_hi, p.y());
    }
    u0 = std::max(0, static_cast<int>(std::ceil(x_lo)));
    u1 = std::min(image.width - 1, static_cast<int>(std::floor(x_hi)));
    v0 = std::max(0, static_cast<int>(std::ceil(y_lo)));
    v1 = std::min(image.height - 1, static_cast<int>(std::floor(y_hi)));
    if (u1 < u0 || v1 < v0) return {};
    inside = cv::Mat1b::zeros(v1 - v0 + 1, u1 - u0 + 1);
    // Scan lines through the pixel centres: the edges' crossings, sorted, bound the inside runs
    // (even-odd rule; an edge counts for rows v with min(y) <= v < max(y)).
    std::vector<double> crossings;
    for (int v = v0; v <= v1; ++v) {
      crossings.clear();
      for (std::size_t i = 0; i < outline_px.size(); ++i) {
        const Eigen::Vector2d& a = outline_px[i];
        const Eigen::Vector2d& b = outline_px[(i + 1) % outline_px.size()];
        if ((a.y() <= v) == (b.y() <= v)) continue;
        crossings.push_back(a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        const int from = std::max(u0, static_cast<int>(std::ceil(crossings[k])));
        const int to = std::min(u1, static_cast<int>(std::ceil(crossings[k + 1])) - 1);
        for (int u = from; u <= to; ++u) inside(v - v0, u - u0) = 1;
      }
    }
    // Off the rim: a pixel whose 4 neighbours are inside too (beyond the box counts as outside).
    cv::Mat1b off_rim;
    cv::erode(inside, off_rim, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)),
              cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    if (cv::countNonZero(off_rim) > 0) inside = off_rim;
  } else {
    const int uc = static_cast<int>(std::lround(centre_px.x()));
    const int vc = static_cast<int>(std::lround(centre_px.y()));
    u0 = std::max(0, uc - 1);
    u1 = std::min(image.width - 1, uc + 1);
    v0 = std::max(0, vc - 1);
    v1 = std::min(image.height - 1, vc + 1);
    if (u1 < u0 || v1 < v0) return {};
    inside = cv::Mat1b::ones(v1 - v0 + 1, u1 - u0 + 1);
  }
  std::vector<double> offsets;
  const int w = image.width;
  for (int v = v0; v <= v1; ++v) {
    const std::uint8_t* row = image.row(v);
    for (int u = u0; u <= u1; ++u) {
      if (!inside(v - v0, u - u0)) continue;
      // rgb8: R G B per pixel; ycbcr_ers7: the Y, Cr and Cb rows one after another (image.hpp).
      const Rgb c = image.format == PixelFormat::ycbcr_ers7
                        ? ycbcr_to_rgb(row[u], row[2 * w + u], row[w + u])
                        : Rgb{row[3 * u], row[3 * u + 1], row[3 * u + 2]};
      double hue = 0.0, saturation = 0.0;
      hue_and_saturation(c.r, c.g, c.b, hue, saturation);
      if (saturation < min_saturation || saturation == 0.0) continue;
      offsets.push_back(wrap_deg(hue - reference_hue_deg));
    }
  }
  RegionHue out;
  out.pixels = static_cast<int>(offsets.size());
  if (offsets.empty()) return out;
  const auto mid = offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2);
  std::nth_element(offsets.begin(), mid, offsets.end());
  out.offset_deg = *mid;
  return out;
}

}  // namespace pawprint::vision
