// SPDX-License-Identifier: Apache-2.0
#include "pawprint/hough_shape/hough_shape_core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "pawprint/vision/color.hpp"
#include "pawprint/vision/cv_view.hpp"

namespace pawprint::hough_shape {

namespace {
constexpr int kShift = 4;  // OpenCV drawing in 1/16 px
constexpr double kOne = 1 << kShift;
constexpr double kPi = 3.14159265358979323846;
// A region enclosed by the dilated edges ends about a pixel inside the mark's boundary (the
// Canny edge sits on the boundary ±½ px, the dilation takes one more): regions are grown back by
// one pixel before their pixels are counted.
constexpr int kGrowPx = 1;

constexpr double kMaxSquareAspect = 3.0;
constexpr int kSearchMarginPx = 6;  // around the mark-coloured pixels (edges, blur, dilation)
constexpr double kMaxInteriorEdges = 0.1;  // lone circles: edge pixels allowed in the inner 60%

bool near_border(const cv::Point& p, int w, int h) {
  return p.x <= 1 || p.y <= 1 || p.x >= w - 2 || p.y >= h - 2;
}
}  // namespace

HoughShapeCore::HoughShapeCore(const HoughShapeSettings& s)
    : settings_(s), color_(vision::CompiledMarkColor::from(s.color)) {
  if (s.min_radius_px < 1 || s.max_radius_px < s.min_radius_px) {
    throw std::invalid_argument("need 1 <= min_radius_px <= max_radius_px");
  }
  if (s.canny_high < 1) throw std::invalid_argument("canny_high must be >= 1");
  if (s.circle_votes < 1) throw std::invalid_argument("circle_votes must be >= 1");
  if (s.min_area_px < 1 || s.max_area_px < s.min_area_px) {
    throw std::invalid_argument("need 1 <= min_area_px <= max_area_px");
  }
  if (!(s.polygon_epsilon > 0 && s.polygon_epsilon < 0.5)) {
    throw std::invalid_argument("polygon_epsilon must be in (0, 0.5)");
  }
  if (!(s.blur_sigma_px >= 0)) throw std::invalid_argument("blur_sigma_px must be >= 0");
  if (s.max_marks < 1) throw std::invalid_argument("max_marks must be >= 1");
  if (!s.discs && !s.squares) throw std::invalid_argument("enable discs, squares or both");
  if (s.blur_sigma_px > 2) throw std::invalid_argument("blur_sigma_px must be <= 2 (5 taps)");
  // Taps of a sampled Gaussian, scaled to sum to 256 (first pass keeps 4 more bits: >> 4, then
  // >> 12 in the second). sigma 0: no blur.
  if (s.blur_sigma_px <= 0) {
    blur_taps_[0] = blur_taps_[1] = 0;
    blur_taps_[2] = 256;
  } else {
    double g[3];
    for (int i = 0; i < 3; ++i) g[i] = std::exp(-(i * i) / (2 * s.blur_sigma_px * s.blur_sigma_px));
    const double total = g[0] + 2 * g[1] + 2 * g[2];
    blur_taps_[1] = static_cast<int>(std::lround(256 * g[1] / total));
    blur_taps_[0] = static_cast<int>(std::lround(256 * g[2] / total));
    blur_taps_[2] = 256 - 2 * blur_taps_[0] - 2 * blur_taps_[1];
  }
}

void HoughShapeCore::blur(const cv::Mat& in, cv::Mat& out) {
  // Separable 5-tap Gaussian in integers (weights sum to 256 per pass); replicated borders. The
  // search region is small, and OpenCV's GaussianBlur costs more to set up than this does to run.
  const int rows = in.rows, cols = in.cols;
  out.create(rows, cols, CV_8UC1);
  if (blur_taps_[2] == 256) {
    in.copyTo(out);
    return;
  }
  tmp_.resize(static_cast<std::size_t>(rows) * cols);
  const int* k = blur_taps_;
  for (int y = 0; y < rows; ++y) {
    const std::uint8_t* r[5];
    for (int i = 0; i < 5; ++i) r[i] = in.ptr<std::uint8_t>(std::clamp(y + i - 2, 0, rows - 1));
    std::uint16_t* t = tmp_.data() + static_cast<std::size_t>(y) * cols;
    for (int x = 0; x < cols; ++x) {
      t[x] = static_cast<std::uint16_t>(
          (k[0] * (r[0][x] + r[4][x]) + k[1] * (r[1][x] + r[3][x]) + k[2] * r[2][x] + 8) >> 4);
    }
  }
  for (int y = 0; y < rows; ++y) {
    const std::uint16_t* t = tmp_.data() + static_cast<std::size_t>(y) * cols;
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < cols; ++x) {
      const int x0 = std::max(x - 2, 0), x1 = std::max(x - 1, 0);
      const int x3 = std::min(x + 1, cols - 1), x4 = std::min(x + 2, cols - 1);
      o[x] = static_cast<std::uint8_t>(
          (k[0] * (t[x0] + t[x4]) + k[1] * (t[x1] + t[x3]) + k[2] * t[x] + (1 << 11)) >> 12);
    }
  }
}

void HoughShapeCore::hough_circles(const cv::Mat& image, std::vector<cv::Vec4f>& circles) const {
  cv::HoughCircles(image, circles, cv::HOUGH_GRADIENT, 1.0, settings_.min_distance_px,
                   settings_.canny_high, settings_.circle_votes, settings_.min_radius_px,
                   settings_.max_radius_px);
}

namespace {

// Mean distance (px) of the outline's points away from the frame border to a closed polygon.
double residual_to_polygon(const std::vector<cv::Point>& contour,
                           const std::vector<cv::Point2f>& polygon, int w, int h) {
  double sum = 0;
  int n = 0;
  const std::size_t k = polygon.size();
  for (const cv::Point& p : contour) {
    if (near_border(p, w, h)) continue;
    double best = 1e18;
    for (std::size_t i = 0; i < k; ++i) {
      const cv::Point2f a = polygon[i], b = polygon[(i + 1) % k];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double len2 = dx * dx + dy * dy;
      double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
      best = std::min(best, ex * ex + ey * ey);
    }
    sum += std::sqrt(best);
    ++n;
  }
  return n > 0 ? sum / n : 1e9;
}

// approxPolyDP puts the corners on the outline, which blur and dilation have rounded: fit a line
// to the middle of each side instead and intersect neighbouring sides.
std::vector<cv::Point2f> refine_polygon(const std::vector<cv::Point>& contour,
                                        const std::vector<cv::Point>& corners) {
  const std::size_t k = corners.size();
  std::vector<std::size_t> at(k, 0);
  for (std::size_t i = 0; i < k; ++i) {
    at[i] = static_cast<std::size_t>(std::find(contour.begin(), contour.end(), corners[i]) -
                                     contour.begin());
  }
  std::vector<cv::Vec4f> lines(k);
  const std::size_t n = contour.size();
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t a = at[i], b = at[(i + 1) % k];
    const std::size_t len = (b + n - a) % n;
    std::vector<cv::Point2f> side;
    for (std::size_t j = len / 5; j <= len - len / 5 && len >= 5; ++j) {
      side.emplace_back(static_cast<float>(contour[(a + j) % n].x),
                        static_cast<float>(contour[(a + j) % n].y));
    }
    if (side.size() >= 3) {
      cv::fitLine(side, lines[i], cv::DIST_L2, 0, 0.01, 0.01);
    } else {
      const cv::Point2f p(corners[i]), q(corners[(i + 1) % k]);
      const cv::Point2f d = q - p;
      const float norm = std::max(1e-6f, std::hypot(d.x, d.y));
      lines[i] = cv::Vec4f(d.x / norm, d.y / norm, p.x, p.y);
    }
  }
  std::vector<cv::Point2f> out;
  for (std::size_t i = 0; i < k; ++i) {
    const cv::Vec4f& l1 = lines[(i + k - 1) % k];
    const cv::Vec4f& l2 = lines[i];
    const float det = l1[0] * l2[1] - l1[1] * l2[0];
    if (std::abs(det) < 1e-3f) {
      out.emplace_back(corners[i]);
      continue;
    }
    // p1 + t d1 = p2 + s d2
    const float t = ((l2[2] - l1[2]) * l2[1] - (l2[3] - l1[3]) * l2[0]) / det;
    out.emplace_back(l1[2] + t * l1[0], l1[3] + t * l1[1]);
  }
  return out;
}

}  // namespace

double HoughShapeCore::square_residual(const std::vector<cv::Point>& contour, double area, int w,
                                       int h) const {
  bool touches_border = false;
  for (const cv::Point& p : contour) touches_border = touches_border || near_border(p, w, h);
  std::vector<cv::Point> approx;
  const double perimeter = cv::arcLength(contour, true);
  // Small marks have rounded corners after blur and dilation: a coarser tolerance still finds
  // their four corners. A square cut by the frame shows 3 to 6 corners, the extra ones on the
  // frame border.
  for (double scale : {1.0, 1.5, 2.0}) {
    cv::approxPolyDP(contour, approx, scale * settings_.polygon_epsilon * perimeter, true);
    if (!cv::isContourConvex(approx)) continue;
    int corners = 0;
    for (const cv::Point& p : approx) corners += !near_border(p, w, h);
    const bool ok = touches_border ? approx.size() >= 3 && approx.size() <= 6 && corners <= 4
                                   : approx.size() == 4;
    if (!ok) continue;
    // fill = region area / polygon area: an ellipse's largest inscribed quadrilateral leaves
    // pi/2 = 1.57; blur and dilation round a small square's corners, up to about 1.35.
    const double fill = area / std::max(1.0, cv::contourArea(approx));
    if (fill <= 0.85 || fill >= 1.4) continue;
    const std::vector<cv::Point2f> polygon = refine_polygon(contour, approx);
    if (!touches_border) {
      // A square seen from 25° above the floor is foreshortened 2.4 : 1 at most; a strip of tape
      // is much longer than wide.
      double shortest = 1e9, longest = 0;
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const double side = cv::norm(polygon[(i + 1) % polygon.size()] - polygon[i]);
        shortest = std::min(shortest, side);
        longest = std::max(longest, side);
      }
      if (longest > kMaxSquareAspect * shortest) continue;
    }
    return residual_to_polygon(contour, polygon, w, h);
  }
  return occluded_square_residual(contour, area, w, h);
}

double HoughShapeCore::occluded_square_residual(const std::vector<cv::Point>& contour, double area,
                                                int w, int h) const {
  // A square with something in front of it (the robot's own paw over a mark it is about to
  // reach) has a bite out of its outline, so the outline is not convex. Its convex hull restores
  // the square's sides, with the bite's chord as one more side where it cuts a corner; the bite's
  // own points lie inside the hull and are left out of the residual, as the frame border's are.
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  const double hull_area = cv::contourArea(hull);
  // A bite: at least 5 % of the hull missing (a whole disc or square misses under 3 %, its
  // pixel steps), and most of the square visible, not a fragment.
  if (hull_area <= 0 || area > 0.95 * hull_area || area < 0.75 * hull_area) return -1;
  const double perimeter = cv::arcLength(hull, true);
  for (double scale : {1.0, 1.5, 2.0}) {
    std::vector<cv::Point> approx;
    cv::approxPolyDP(hull, approx, scale * settings_.polygon_epsilon * perimeter, true);
    if (approx.size() != 4 && approx.size() != 5) continue;  // 5: a corner cut by the chord
    const std::vector<cv::Point2f> polygon(approx.begin(), approx.end());
    // The square's own sides are the four longest (the chord may be short): the same aspect
    // bound as a whole square's.
    std::vector<double> sides;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      sides.push_back(cv::norm(polygon[(i + 1) % polygon.size()] - polygon[i]));
    }
    std::sort(sides.begin(), sides.end());
    if (sides.back() > kMaxSquareAspect * sides[sides.size() - 4]) continue;
    // The outline's points on the hull (within 1.5 px): the visible sides. They must be most of
    // the outline, and fit the polygon as a whole square's would.
    std::vector<cv::Point> on_hull;
    for (const cv::Point& p : contour) {
      if (cv::pointPolygonTest(approx, cv::Point2f(p), true) < 1.5) on_hull.push_back(p);
    }
    if (on_hull.size() < 0.7 * contour.size()) continue;
    return residual_to_polygon(on_hull, polygon, w, h);
  }
  return -1;
}

double HoughShapeCore::ellipse_residual(const std::vector<cv::Point>& contour, int w, int h) const {
  std::vector<cv::Point2f> pts;
  pts.reserve(contour.size());
  for (const cv::Point& p : contour) {
    if (!near_border(p, w, h)) pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  }
  if (pts.size() < 8) return -1;
  cv::Point2f centre;
  double a = 0, b = 0, t = 0;
  if (pts.size() == contour.size()) {
    // A whole outline: the ellipse with the polygon's area moments (no fit needed). Its axes are
    // 2 sqrt(eigenvalues of the covariance).
    const cv::Moments m = cv::moments(contour);
    if (m.m00 <= 0) return -1;
    centre = cv::Point2f(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00));
    const double cxx = m.mu20 / m.m00, cyy = m.mu02 / m.m00, cxy = m.mu11 / m.m00;
    const double mean = (cxx + cyy) / 2,
                 diff = std::sqrt((cxx - cyy) * (cxx - cyy) / 4 + cxy * cxy);
    a = 2 * std::sqrt(std::max(0.0, mean + diff));
    b = 2 * std::sqrt(std::max(0.0, mean - diff));
    t = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  } else {
    // Cut by the frame: fit the visible arc.
    const cv::RotatedRect e = cv::fitEllipse(pts);
    centre = e.center;
    a = e.size.width / 2.0;
    b = e.size.height / 2.0;
    t = e.angle * kPi / 180.0;
  }
  if (!(a > 1 && b > 1) || std::min(a, b) / std::max(a, b) < 0.25) return -1;
  const double ct = std::cos(t), st = std::sin(t);
  // Mean radial deviation in the ellipse's normalised coordinates, in pixels of the mean radius.
  double dev = 0;
  for (const cv::Point2f& p : pts) {
    const double x = p.x - centre.x, y = p.y - centre.y;
    const double xr = (ct * x + st * y) / a, yr = (-st * x + ct * y) / b;
    dev += std::abs(std::sqrt(xr * xr + yr * yr) - 1.0);
  }
  dev /= static_cast<double>(pts.size());
  // Contour points sit on the pixel grid: half a pixel of the smaller radius is noise, not shape.
  if (dev > 0.06 + 0.5 / std::min(a, b)) return -1;
  return dev * std::sqrt(a * b);
}

bool HoughShapeCore::evaluate(const Image& image, const Candidate& c, Detection& out) {
  const int w = image.width;
  const int h = image.height;
  cv::Rect roi;
  if (c.contour < 0) {
    const int x0 = static_cast<int>(std::floor(c.centre.x - c.radius)) - 2;
    const int y0 = static_cast<int>(std::floor(c.centre.y - c.radius)) - 2;
    const int side = static_cast<int>(std::ceil(2 * c.radius)) + 5;
    roi = cv::Rect(x0, y0, side, side);
  } else {
    const cv::Rect b = cv::boundingRect(contours_[c.contour]);
    roi = cv::Rect(b.x - kGrowPx - 1, b.y - kGrowPx - 1, b.width + 2 * kGrowPx + 2,
                   b.height + 2 * kGrowPx + 2);
  }
  roi &= cv::Rect(0, 0, w, h);
  if (roi.empty()) return false;
  region_.create(roi.size(), CV_8UC1);
  region_.setTo(0);
  if (c.contour < 0) {
    const cv::Point centre(static_cast<int>(std::lround((c.centre.x - roi.x) * kOne)),
                           static_cast<int>(std::lround((c.centre.y - roi.y) * kOne)));
    cv::circle(region_, centre, static_cast<int>(std::lround(c.radius * kOne)), cv::Scalar(255),
               cv::FILLED, cv::LINE_8, kShift);
  } else {
    cv::drawContours(region_, contours_, c.contour, cv::Scalar(255), cv::FILLED, cv::LINE_8,
                     cv::noArray(), 0, -roi.tl());
    cv::dilate(
        region_, region_,
        cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(2 * kGrowPx + 1, 2 * kGrowPx + 1)));
  }

  // Pixel statistics of the visible shape, and its colour.
  std::int64_t n = 0, su = 0, sv = 0, coloured = 0;
  int u_min = w, v_min = h, u_max = -1, v_max = -1;
  row_first_.assign(roi.height, roi.width);  // each row's first and last pixel, for the outline
  row_last_.assign(roi.height, -1);
  for (int y = 0; y < roi.height; ++y) {
    const std::uint8_t* r = region_.ptr<std::uint8_t>(y);
    const std::uint8_t* col = color_mask_.ptr<std::uint8_t>(roi.y + y) + roi.x;
    for (int x = 0; x < roi.width; ++x) {
      if (!r[x]) continue;
      row_first_[y] = std::min(row_first_[y], x);
      row_last_[y] = x;
      ++n;
      su += x;
      sv += y;
      coloured += col[x];
      u_min = std::min(u_min, x);
      u_max = std::max(u_max, x);
      v_min = std::min(v_min, y);
      v_max = std::max(v_max, y);
    }
  }
  if (n < settings_.min_area_px || n > settings_.max_area_px) return false;
  const double color_fraction = static_cast<double>(coloured) / static_cast<double>(n);
  if (settings_.color_gate && color_fraction < settings_.gate_min_fraction) return false;

  double quality = c.quality;
  if (c.contour < 0) {
    // A lone Hough circle: how much of its outline (inside the frame) lies on an edge.
    int sampled = 0, supported = 0;
    const int steps = std::max(16, static_cast<int>(std::ceil(2 * kPi * c.radius)));
    for (int i = 0; i < steps; ++i) {
      const double t = 2 * kPi * i / steps;
      const int ix = static_cast<int>(std::lround(c.centre.x + c.radius * std::cos(t)));
      const int iy = static_cast<int>(std::lround(c.centre.y + c.radius * std::sin(t)));
      if (ix < 1 || iy < 1 || ix >= w - 1 || iy >= h - 1) continue;
      ++sampled;
      supported += pixel(closed_, ix, iy) != 0;
    }
    if (sampled == 0) return false;
    quality = static_cast<double>(supported) / sampled;
    if (quality < settings_.min_edge_support) return false;
    // A disc has no edges inside: noise, strips and textures do.
    int inside = 0, edged = 0;
    const double r_in = 0.6 * c.radius;
    for (int y = static_cast<int>(std::ceil(c.centre.y - r_in)); y <= c.centre.y + r_in; ++y) {
      for (int x = static_cast<int>(std::ceil(c.centre.x - r_in)); x <= c.centre.x + r_in; ++x) {
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        if (std::hypot(x - c.centre.x, y - c.centre.y) > r_in) continue;
        ++inside;
        edged += pixel(edges_, x, y) != 0;
      }
    }
    if (inside > 0 && edged > kMaxInteriorEdges * inside) return false;
  }

  out.centre_px = Eigen::Vector2d(roi.x + static_cast<double>(su) / static_cast<double>(n),
                                  roi.y + static_cast<double>(sv) / static_cast<double>(n));
  out.box = PixelBox{roi.x + u_min, roi.y + v_min, roi.x + u_max, roi.y + v_max};
  out.pixel_count = static_cast<int>(n);
  out.confidence = std::clamp(quality * (settings_.color_gate ? color_fraction : 1.0), 0.0, 1.0);
  out.score = out.confidence * static_cast<double>(n);
  out.shape = c.shape;
  out.outline_px = outline(roi, v_min, v_max);
  return true;
}

std::vector<Eigen::Vector2d> HoughShapeCore::outline(const cv::Rect& roi, int v_min, int v_max) {
  const int w = color_mask_.cols;
  const int h = color_mask_.rows;
  // Rows of the image, first and last pixel: the shape's region (row_first_/row_last_ are its
  // rows in roi) ...
  std::vector<int> first(h, w), last(h, -1);
  for (int y = v_min; y <= v_max; ++y) {
    if (row_last_[y] < 0) continue;
    first[roi.y + y] = roi.x + row_first_[y];
    last[roi.y + y] = roi.x + row_last_[y];
  }
  int top = roi.y + v_min, bottom = roi.y + v_max;
  if (settings_.color_gate) {
    // ... and, with the colour gate, every mark-coloured pixel connected to its coloured pixels
    // (8-connected, within the shape's box grown by its size): the floor check must see the
    // whole red thing, e.g. a box's red sides below the square of its top face. Bounded, so a
    // red carpet costs no more than a window; and if they reach every edge of the window that
    // lies inside the image (at least two), they are the background (a red floor), not the
    // thing's sides: the shape alone. (Touching one edge is a neighbouring red thing, and the
    // thing's sides must still count: a red box's top face alone is a square of the mark's size.)
    const std::vector<int> shape_first = first, shape_last = last;
    const int shape_top = top, shape_bottom = bottom;
    bool touches[4] = {false, false, false, false};  // left, right, top, bottom
    const int gw = roi.width, gh = roi.height;
    const cv::Rect window = cv::Rect(roi.x - gw, roi.y - gh, 3 * gw, 3 * gh) & cv::Rect(0, 0, w, h);
    visited_.create(window.size(), CV_8UC1);
    visited_.setTo(0);
    flood_.clear();
    for (int y = v_min; y <= v_max; ++y) {
      const std::uint8_t* r = region_.ptr<std::uint8_t>(y);
      for (int x = 0; x < roi.width; ++x) {
        const int u = roi.x + x, v = roi.y + y;
        if (r[x] && color_mask_.at<std::uint8_t>(v, u)) flood_.emplace_back(u, v);
      }
    }
    for (const cv::Point& p : flood_) visited_.at<std::uint8_t>(p.y - window.y, p.x - window.x) = 1;
    while (!flood_.empty()) {
      const cv::Point p = flood_.back();
      flood_.pop_back();
      first[p.y] = std::min(first[p.y], p.x);
      last[p.y] = std::max(last[p.y], p.x);
      top = std::min(top, p.y);
      bottom = std::max(bottom, p.y);
      touches[0] = touches[0] || p.x == window.x;
      touches[1] = touches[1] || p.x == window.x + window.width - 1;
      touches[2] = touches[2] || p.y == window.y;
      touches[3] = touches[3] || p.y == window.y + window.height - 1;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const cv::Point q(p.x + dx, p.y + dy);
          if (!window.contains(q) || !color_mask_.at<std::uint8_t>(q.y, q.x)) continue;
          std::uint8_t& seen = visited_.at<std::uint8_t>(q.y - window.y, q.x - window.x);
          if (seen) continue;
          seen = 1;
          flood_.push_back(q);
        }
      }
    }
    const bool inside[4] = {window.x > 0, (window.x + window.width) < w, window.y > 0,
                            (window.y + window.height) < h};
    int inner_edges = 0;
    bool spills = true;
    for (int k = 0; k < 4; ++k) {
      inner_edges += inside[k];
      spills = spills && (!inside[k] || touches[k]);
    }
    if (spills && inner_edges >= 2) {
      first = shape_first;
      last = shape_last;
      top = shape_top;
      bottom = shape_bottom;
    }
  }
  // One run per row from its first to its last pixel; a row without any (not in a connected
  // region) repeats the row above.
  std::vector<int> f, l;
  for (int v = top; v <= bottom; ++v) {
    const bool empty = last[v] < 0;
    f.push_back(empty ? f.back() : first[v]);
    l.push_back(empty ? l.back() : last[v]);
  }
  return outline_of_row_runs(top, f, l);
}

std::uint8_t HoughShapeCore::pixel(const cv::Mat& in_roi, int x, int y) const {
  const int rx = x - roi_.x, ry = y - roi_.y;
  if (rx < 0 || ry < 0 || rx >= roi_.width || ry >= roi_.height) return 0;
  return in_roi.at<std::uint8_t>(ry, rx);
}

cv::Rect HoughShapeCore::search_region(int w, int h) {
  if (!settings_.color_gate) return cv::Rect(0, 0, w, h);
  // Rows and columns with at least two mark-coloured pixels (single pixels are noise). A shape
  // that is at least gate_min_fraction mark-coloured lies within half its size of them.
  row_hits_.assign(h, 0);
  col_hits_.assign(w, 0);
  std::uint16_t* __restrict cols = col_hits_.data();
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* __restrict m = color_mask_.ptr<std::uint8_t>(v);
    unsigned n = 0;
    for (int u = 0; u < w; ++u) n += m[u];
    row_hits_[v] = static_cast<int>(n);
    if (n == 0) continue;
    for (int u = 0; u < w; ++u) cols[u] = static_cast<std::uint16_t>(cols[u] + m[u]);
  }
  int v0 = 0, v1 = h - 1, u0 = 0, u1 = w - 1;
  while (v0 < h && row_hits_[v0] < 2) ++v0;
  while (v1 >= 0 && row_hits_[v1] < 2) --v1;
  while (u0 < w && col_hits_[u0] < 2) ++u0;
  while (u1 >= 0 && col_hits_[u1] < 2) --u1;
  if (v0 > v1 || u0 > u1) return {};
  const int mu = std::max(kSearchMarginPx, (u1 - u0 + 1) / 2);
  const int mv = std::max(kSearchMarginPx, (v1 - v0 + 1) / 2);
  return cv::Rect(cv::Point(u0 - mu, v0 - mv), cv::Point(u1 + mu + 1, v1 + mv + 1)) &
         cv::Rect(0, 0, w, h);
}

std::vector<Detection> HoughShapeCore::detect(const Image& image, Image* edge_mask) {
  if (image.format == PixelFormat::mono8) {
    throw std::invalid_argument("hough_shape needs an rgb8 or ycbcr_ers7 frame, got mono8");
  }
  std::vector<Detection> marks;
  if (image.empty()) {
    if (edge_mask != nullptr) *edge_mask = Image::make(0, 0, PixelFormat::mono8);
    return marks;
  }
  const int w = image.width;
  const int h = image.height;

  // The colour test first: it is cheap, and with the gate on it bounds where a mark can be.
  color_mask_.create(h, w, CV_8UC1);
  vision::classify_rows(image, 0, h, color_, color_mask_.ptr<std::uint8_t>(0));
  const cv::Rect roi = search_region(w, h);
  roi_ = roi;
  if (roi.empty()) {
    if (edge_mask != nullptr) *edge_mask = Image::make(w, h, PixelFormat::mono8);
    return marks;
  }

  // 1. Evidence image (inside the search region).
  cv::Mat evidence;
  if (image.format == PixelFormat::ycbcr_ers7) {
    evidence =
        vision::band(image, settings_.channel == EvidenceChannel::redness ? vision::Band::cr
                                                                          : vision::Band::y)(roi);
  } else {
    channel_.create(roi.height, roi.width, CV_8UC1);
    for (int v = 0; v < roi.height; ++v) {
      const std::uint8_t* p = image.row(roi.y + v) + 3 * roi.x;
      std::uint8_t* o = channel_.ptr<std::uint8_t>(v);
      if (settings_.channel == EvidenceChannel::redness) {
        vision::chroma_red_row(p, o, roi.width);
      } else {
        vision::luma_row(p, o, roi.width);
      }
    }
    evidence = channel_;
  }
  blur(evidence, blurred_);

  // 2. Edges, closed at the frame border (not at the sides of the search region: nothing that
  // could be a mark reaches them).
  cv::Canny(blurred_, edges_, settings_.canny_high / 2.0, settings_.canny_high);
  if (edge_mask != nullptr) {
    // With the gate, only the edges of mark-coloured regions (within a pixel of one): the edges
    // of other things inside a mark's box (a paw beside a turned square fills its box's
    // corners) are not the mark's, and the self-occlusion test reads this mask as its pixels.
    *edge_mask = Image::make(w, h, PixelFormat::mono8);
    if (settings_.color_gate) {
      cv::dilate(color_mask_(roi), near_colour_, cv::Mat());
      cv::threshold(near_colour_, near_colour_, 0, 255, cv::THRESH_BINARY);  // 1 → 255
      cv::bitwise_and(edges_, near_colour_, vision::as_mat(*edge_mask)(roi));
    } else {
      edges_.copyTo(vision::as_mat(*edge_mask)(roi));
    }
  }
  edges_.copyTo(closed_);
  cv::Mat& closed = closed_;
  const cv::Scalar on(255);
  if (roi.x == 0) cv::line(closed, {0, 0}, {0, roi.height - 1}, on);
  if (roi.y == 0) cv::line(closed, {0, 0}, {roi.width - 1, 0}, on);
  if (roi.x + roi.width == w)
    cv::line(closed, {roi.width - 1, 0}, {roi.width - 1, roi.height - 1}, on);
  if (roi.y + roi.height == h)
    cv::line(closed, {0, roi.height - 1}, {roi.width - 1, roi.height - 1}, on);
  cv::dilate(closed, closed, cv::Mat());

  std::vector<Candidate> candidates;
  circles_.clear();
  if (settings_.discs) {
    hough_circles(blurred_, circles_);
    for (cv::Vec4f& k : circles_) {
      k[0] += static_cast<float>(roi.x);
      k[1] += static_cast<float>(roi.y);
    }
  }
  std::vector<bool> circle_used(circles_.size(), false);

  contours_.clear();
  hierarchy_.clear();
  cv::findContours(closed, contours_, hierarchy_, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE, roi.tl());
  for (std::size_t i = 0; i < contours_.size(); ++i) {
    if (hierarchy_[i][3] < 0) continue;  // outer boundaries of edge rings: not a region
    const std::vector<cv::Point>& contour = contours_[i];
    const double area = cv::contourArea(contour);
    if (area < 0.25 * settings_.min_area_px || area > settings_.max_area_px) continue;
    Candidate c;
    c.contour = static_cast<int>(i);
    // Model choice: the square (refined quadrilateral) or the ellipse, whichever outline fits
    // the region better (mean distance, px). Quality = 1 / (1 + residual).
    const double sq = settings_.squares ? square_residual(contour, area, w, h) : -1;
    const double el = settings_.discs ? ellipse_residual(contour, w, h) : -1;
    if (sq >= 0 && (el < 0 || sq <= el)) {
      c.shape = "square";
      c.quality = 1.0 / (1.0 + sq);
    } else if (el >= 0) {
      c.shape = "disc";
      c.quality = 1.0 / (1.0 + el);
    }
    if (c.quality > 0 && settings_.discs) {
      // Hough circles centred in a region already recognised are the same mark.
      for (std::size_t k = 0; k < circles_.size(); ++k) {
        const cv::Point2f centre(circles_[k][0], circles_[k][1]);
        if (cv::pointPolygonTest(contour, centre, false) >= 0) circle_used[k] = true;
      }
    }
    if (c.quality > 0) candidates.push_back(c);
  }
  for (std::size_t k = 0; k < circles_.size(); ++k) {
    if (circle_used[k] || circles_[k][2] < settings_.min_radius_px) continue;
    Candidate c;
    c.shape = "disc";
    c.centre = cv::Point2f(circles_[k][0], circles_[k][1]);
    c.radius = circles_[k][2];
    candidates.push_back(c);
  }
  if (candidates.empty()) return marks;

  std::vector<Detection> found;
  for (const Candidate& c : candidates) {
    Detection d;
    if (evaluate(image, c, d)) found.push_back(std::move(d));
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  for (const Detection& d : found) {
    bool overlaps = false;
    for (const Detection& m : marks) {
      const auto inside = [](const Eigen::Vector2d& p, const PixelBox& b) {
        return p.x() >= b.u_min && p.x() <= b.u_max && p.y() >= b.v_min && p.y() <= b.v_max;
      };
      overlaps = overlaps || inside(d.centre_px, m.box) || inside(m.centre_px, d.box);
    }
    if (overlaps) continue;
    marks.push_back(d);
    if (static_cast<int>(marks.size()) >= settings_.max_marks) break;
  }
  return marks;
}

}  // namespace pawprint::hough_shape
