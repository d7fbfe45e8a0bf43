// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/polygon.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace pawprint {
namespace {

Eigen::Vector2d closest_on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

}  // namespace

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                          return (a - b).norm() < 1e-12;
                        }),
            pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower hull
    while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {  // upper hull
    while (k >= t && cross2(hull[k - 1] - hull[k - 2], pts[i - 1] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double polygon_margin(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.empty()) return -std::numeric_limits<double>::infinity();
  if (poly.size() < 3) {
    const Eigen::Vector2d q = poly.size() == 1 ? poly[0] : closest_on_segment(poly[0], poly[1], p);
    return -(q - p).norm();
  }
  bool inside = true;
  double inner = std::numeric_limits<double>::infinity();
  double outer = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double len = (b - a).norm();
    if (len <= 0.0) continue;
    const double signed_distance = cross2(b - a, p - a) / len;  // > 0 left of a→b = inside
    if (signed_distance < 0.0) inside = false;
    inner = std::min(inner, signed_distance);
    outer = std::min(outer, (closest_on_segment(a, b, p) - p).norm());
  }
  return inside ? inner : -outer;
}

Eigen::Vector2d closest_point_in_polygon(const std::vector<Eigen::Vector2d>& poly,
                                         const Eigen::Vector2d& p) {
  if (polygon_margin(poly, p) >= 0.0) return p;
  Eigen::Vector2d best = poly.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d q = closest_on_segment(poly[i], poly[(i + 1) % poly.size()], p);
    if ((q - p).norm() < best_d) {
      best_d = (q - p).norm();
      best = q;
    }
  }
  return best;
}

}  // namespace pawprint
