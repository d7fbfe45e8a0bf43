// SPDX-License-Identifier: Apache-2.0
// The reach zone's top view (reach_zone.hpp), drawn with OpenCV through pawprint_vision.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <opencv2/imgproc.hpp>

#include "pawprint/skills/reach_zone.hpp"
#include "pawprint/vision/cv_view.hpp"

namespace pawprint::skills {

namespace {

cv::Scalar bgr(std::uint8_t r, std::uint8_t g, std::uint8_t b) { return cv::Scalar(b, g, r); }
cv::Scalar bgr(const std::array<std::uint8_t, 3>& c) { return bgr(c[0], c[1], c[2]); }

// Cell colours: reachable only, visible only, both (usable).
const cv::Scalar kReachColour = bgr(120, 160, 230);
const cv::Scalar kVisibleColour = bgr(215, 215, 170);
const cv::Scalar kUsableColour = bgr(40, 170, 70);
const cv::Scalar kBackground = bgr(250, 250, 250);
const cv::Scalar kInk = bgr(30, 30, 30);

/// Floor coordinates → pixels: x up the image, y to the left.
struct View {
  double x_max = 0.0, y_max = 0.0, scale = 0.0;
  int pad = 0;
  cv::Point px(const Eigen::Vector2d& p) const {
    return cv::Point(pad + static_cast<int>(std::lround((y_max - p.y()) * scale)),
                     pad + static_cast<int>(std::lround((x_max - p.x()) * scale)));
  }
};

}  // namespace

Image draw_reach_zone(const ReachZone& zone, const std::vector<ZoneOutline>& outlines,
                      const std::vector<ZoneMarker>& markers, double px_per_m) {
  // The picture covers both paws' grids, the four feet and every outline and marker.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  const auto grow = [&](const Eigen::Vector2d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector2d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector2d::Constant(r));
  };
  for (const PawZone& z : zone.paws) {
    if (z.nx <= 0 || z.ny <= 0) continue;
    grow(z.centre(0, 0), z.cell_m);
    grow(z.centre(z.nx - 1, z.ny - 1), z.cell_m);
  }
  std::array<Eigen::Vector2d, 4> feet;
  for (const Leg leg : kAllLegs) {
    const std::size_t i = static_cast<std::size_t>(leg);
    feet[i] = zone.floor.to_2d(zone.stance.contact_m[i]);
    grow(feet[i], 0.02);
  }
  for (const ZoneOutline& o : outlines) {
    for (const Eigen::Vector2d& p : o.polygon_m) grow(p, 0.005);
  }
  for (const ZoneMarker& m : markers) grow(m.floor_m, 0.005);
  if (!(hi.x() > lo.x())) {
    lo = Eigen::Vector2d(-0.1, -0.1);
    hi = Eigen::Vector2d(0.1, 0.1);
  }
  View view;
  view.scale = px_per_m > 0.0 ? px_per_m : 2500.0;
  view.pad = 12;
  view.x_max = hi.x();
  view.y_max = hi.y();
  const int map_w = 2 * view.pad + static_cast<int>(std::ceil((hi.y() - lo.y()) * view.scale));
  const int map_h = 2 * view.pad + static_cast<int>(std::ceil((hi.x() - lo.x()) * view.scale));
  const int line_h = 18;
  const int legend_lines = 3 + static_cast<int>(outlines.size());
  const int width = std::max(map_w, 420);
  const int height = map_h + legend_lines * line_h + 10;
  cv::Mat img(height, width, CV_8UC3, kBackground);

  // Cells.
  for (const PawZone& z : zone.paws) {
    const Eigen::Vector2d half = Eigen::Vector2d::Constant(0.5 * z.cell_m);
    for (int iy = 0; iy < z.ny; ++iy) {
      for (int ix = 0; ix < z.nx; ++ix) {
        const std::uint8_t f = z.cells[static_cast<std::size_t>(iy * z.nx + ix)];
        if (f == 0) continue;
        const cv::Scalar c = (f & kUsable) == kUsable ? kUsableColour
                             : (f & kReachable) != 0  ? kReachColour
                                                      : kVisibleColour;
        // Edge to edge, so neighbouring cells meet without a gap.
        const cv::Point a = view.px(z.centre(ix, iy) + half);
        const cv::Point b = view.px(z.centre(ix, iy) - half);
        cv::rectangle(img, a, b - cv::Point(1, 1), c, cv::FILLED);
      }
    }
  }
  // The support polygon of the four feet (thin) and the body origin (a cross).
  const auto body = [&](double x, double y) { return view.px(Eigen::Vector2d(x, y)); };
  {
    const Leg ring[4] = {Leg::LF, Leg::RF, Leg::RH, Leg::LH};
    std::vector<cv::Point> pts;
    for (const Leg leg : ring) pts.push_back(view.px(feet[static_cast<std::size_t>(leg)]));
    cv::polylines(img, pts, true, bgr(160, 160, 160), 1, cv::LINE_AA);
  }
  cv::drawMarker(img, body(0.0, 0.0), kInk, cv::MARKER_CROSS, 10, 1);
  // Feet: the ball's footprint at each contact, labelled.
  const double ball_px = std::max(3.0, 0.0117 * view.scale);
  for (const Leg leg : kAllLegs) {
    const std::size_t i = static_cast<std::size_t>(leg);
    const cv::Point p = view.px(feet[i]);
    cv::circle(img, p, static_cast<int>(ball_px), kInk, 2, cv::LINE_AA);
    cv::putText(img, std::string(leg_name(leg)), p + cv::Point(-9, -static_cast<int>(ball_px) - 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk, 1, cv::LINE_AA);
  }
  // Outlines and markers.
  for (const ZoneOutline& o : outlines) {
    if (o.polygon_m.size() < 2) continue;
    std::vector<cv::Point> pts;
    for (const Eigen::Vector2d& p : o.polygon_m) pts.push_back(view.px(p));
    cv::polylines(img, pts, true, bgr(o.rgb), 2, cv::LINE_AA);
  }
  for (const ZoneMarker& m : markers) {
    cv::circle(img, view.px(m.floor_m), 3, bgr(m.rgb), cv::FILLED, cv::LINE_AA);
    cv::circle(img, view.px(m.floor_m), 3, kInk, 1, cv::LINE_AA);
  }
  // Legend.
  int y = map_h + line_h;
  const auto swatch = [&](int x, const cv::Scalar& c, const std::string& text) {
    cv::rectangle(img, cv::Point(x, y - 10), cv::Point(x + 12, y + 2), c, cv::FILLED);
    cv::putText(img, text, cv::Point(x + 16, y), cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1,
                cv::LINE_AA);
  };
  swatch(8, kReachColour, "reachable");
  swatch(108, kVisibleColour, "visible");
  swatch(190, kUsableColour, "usable (both)");
  y += line_h;
  for (const PawZone& z : zone.paws) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: reachable %.1f, visible %.1f, usable %.1f cm2",
                  std::string(leg_name(z.leg)).c_str(), z.reachable_cm2, z.visible_cm2,
                  z.usable_cm2);
    cv::putText(img, buf, cv::Point(8, y), cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
    y += line_h;
  }
  for (const ZoneOutline& o : outlines) {
    cv::line(img, cv::Point(8, y - 4), cv::Point(20, y - 4), bgr(o.rgb), 2);
    cv::putText(img, o.label, cv::Point(24, y), cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1,
                cv::LINE_AA);
    y += line_h;
  }
  // Scale bar: 5 cm.
  const int bar = static_cast<int>(std::lround(0.05 * view.scale));
  cv::line(img, cv::Point(width - bar - 10, map_h - 4), cv::Point(width - 10, map_h - 4), kInk, 2);
  cv::putText(img, "5 cm", cv::Point(width - bar / 2 - 26, map_h - 10), cv::FONT_HERSHEY_SIMPLEX,
              0.4, kInk, 1, cv::LINE_AA);
  return vision::image_from_bgr(img);
}

}  // namespace pawprint::skills
