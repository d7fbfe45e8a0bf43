// SPDX-License-Identifier: Apache-2.0
// Convex polygons in floor coordinates (2-D, metres): hull, signed margin, closest point.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace pawprint {

/// The z component of the cross product of two floor vectors (> 0: b is counter-clockwise of a).
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Convex hull, counter-clockwise, of floor points (duplicates and collinear points removed).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);
/// Signed distance of `p` to a convex counter-clockwise polygon: > 0 inside (distance to the
/// nearest edge), < 0 outside (minus the distance to the polygon).
double polygon_margin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
/// The point of a convex counter-clockwise polygon (its inside included) closest to `p`.
Eigen::Vector2d closest_point_in_polygon(const std::vector<Eigen::Vector2d>& polygon,
                                         const Eigen::Vector2d& p);

}  // namespace pawprint
