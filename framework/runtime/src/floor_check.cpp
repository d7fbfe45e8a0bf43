// SPDX-License-Identifier: Apache-2.0
#include "pawprint/runtime/floor_check.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/vision/region_hue.hpp"

namespace pawprint {

FloorShapeMeasure measure_floor_polygon(const std::vector<Eigen::Vector3d>& points_m,
                                        const Eigen::Vector3d& normal) {
  FloorShapeMeasure m;
  const std::size_t n = points_m.size();
  if (n < 3) return m;
  // A basis of the floor plane; coordinates relative to the first vertex (for precision).
  const Eigen::Vector3d up = normal.normalized();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - up * up.x();
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - up * up.y();
  e1.normalize();
  const Eigen::Vector3d e2 = up.cross(e1);
  const Eigen::Vector3d origin = points_m[0];
  std::vector<Eigen::Vector2d> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = points_m[i] - origin;
    q[i] = {d.dot(e1), d.dot(e2)};
  }
  // Green's theorem over the edges: area, first and second moments.
  double a2 = 0.0, cx = 0.0, cy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = q[i];
    const Eigen::Vector2d& r = q[(i + 1) % n];
    const double c = p.x() * r.y() - r.x() * p.y();
    a2 += c;
    cx += (p.x() + r.x()) * c;
    cy += (p.y() + r.y()) * c;
    sxx += (p.x() * p.x() + p.x() * r.x() + r.x() * r.x()) * c;
    syy += (p.y() * p.y() + p.y() * r.y() + r.y() * r.y()) * c;
    sxy += (p.x() * r.y() + 2.0 * p.x() * p.y() + 2.0 * r.x() * r.y() + r.x() * p.y()) * c;
  }
  const double area = a2 / 2.0;  // signed: negative for a clockwise polygon
  if (std::fabs(area) < 1e-12) return m;
  cx /= 6.0 * area;
  cy /= 6.0 * area;
  // Central second moments (the signs of area and of the sums cancel).
  const double ixx = sxx / 12.0 - area * cx * cx;
  const double iyy = syy / 12.0 - area * cy * cy;
  const double ixy = sxy / 24.0 - area * cx * cy;
  Eigen::Matrix2d inertia;
  inertia << ixx, ixy, ixy, iyy;
  const Eigen::Vector2d lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(inertia / area, Eigen::EigenvaluesOnly)
          .eigenvalues();  // ascending
  m.area_m2 = std::fabs(area);
  m.centre_m = origin + cx * e1 + cy * e2;
  m.elongation = lambda(0) > 0.0 ? std::sqrt(lambda(1) / lambda(0)) : 1e9;
  double far = 0.0;
  for (const Eigen::Vector2d& p : q) far = std::max(far, (p - Eigen::Vector2d(cx, cy)).norm());
  m.corner_ratio = far / std::sqrt(m.area_m2);
  return m;
}

namespace {

// The floor under one pixel at `centre`: its two sides (image u and v) mapped; when one of their
// ends is not mapped, `failed` is its status.
struct PixelFootprint {
  double area_m2 = 0.0;
  double longer_side_m = 0.0;
  std::optional<MappingStatus> failed;
};
PixelFootprint pixel_footprint(const FloorMapper& mapper, const ViewGeometry& view,
                               const Eigen::Vector2d& centre) {
  const Eigen::Vector2d ends[4] = {
      centre - Eigen::Vector2d(0.5, 0.0), centre + Eigen::Vector2d(0.5, 0.0),
      centre - Eigen::Vector2d(0.0, 0.5), centre + Eigen::Vector2d(0.0, 0.5)};
  FloorSample at[4];
  mapper.to_floor_batch(ends, 4, view, at);
  PixelFootprint out;
  for (const FloorSample& s : at) {
    if (!s.ok()) {
      out.failed = s.status;
      return out;
    }
  }
  const Eigen::Vector3d across = at[1].point_m - at[0].point_m;
  const Eigen::Vector3d along = at[3].point_m - at[2].point_m;
  out.area_m2 = across.cross(along).norm();
  out.longer_side_m = std::max(across.norm(), along.norm());
  return out;
}

std::string mm(double m) { return fmt::format("{:.1f} mm", m * 1000.0); }

}  // namespace

FloorPoint CameraModelMapper::to_floor(const Eigen::Vector2d& pixel,
                                       const ViewGeometry& view) const {
  FloorPoint f;
  const auto p = ray_floor_point(view, view.camera.axes * pixel_ray(k_, pixel));
  if (!p) {
    f.status = MappingStatus::above_horizon;
    f.reason = "the camera model's ray does not meet the floor";
    return f;
  }
  f.point_m = *p;
  return f;
}

void check_on_floor(Detection& detection, const Image& frame, const FloorMapper& configured,
                    const ViewGeometry& view, const MarkModel& model, const FloorMapper* fallback) {
  FloorCheck& f = detection.floor;
  f = FloorCheck{};
  f.checked = true;
  // The colour first: it needs no mapping, and a thing of another colour is not the mark
  // wherever it lies.
  std::string color_unjudged;
  if (const std::optional<double> class_hue = model.hue_deg()) {
    const vision::RegionHue hue = vision::region_hue(
        frame, detection.outline_px, detection.centre_px, *class_hue, model.min_saturation);
    f.colored_pixels = hue.pixels;
    if (hue.pixels >= kMinColoredPixels) {
      f.color_judged = true;
      f.hue_deg = std::fmod(*class_hue + hue.offset_deg + 360.0, 360.0);
      if (std::abs(hue.offset_deg) > model.hue_tolerance_deg) {
        f.plausible = false;
        f.why = fmt::format("its hue {:.0f}° is not {}'s ({:.0f}° ± {:.0f}°)", f.hue_deg,
                            model.color, *class_hue, model.hue_tolerance_deg);
        return;
      }
    } else {
      color_unjudged = fmt::format(
          "its colour is not judged: {} pixels of saturation {:.2f} or more (at least {})",
          hue.pixels, model.min_saturation, kMinColoredPixels);
    }
  }
  // Size and shape passed: whole, if its colour was judged too.
  const auto judged_whole = [&] {
    if (!color_unjudged.empty()) {
      f.why = color_unjudged;
      return;
    }
    f.whole = true;
  };
  const double lo = model.size_m * (1.0 - model.size_tolerance);
  const double hi = model.size_m * (1.0 + model.size_tolerance);
  // The outline (without one, the centre's pixel) on the floor through `mapper`, or the status of
  // the first point it does not map.
  std::vector<Eigen::Vector3d> points;
  PixelFootprint pixel;
  const auto map_with = [&](const FloorMapper& mapper) -> std::optional<MappingStatus> {
    pixel = pixel_footprint(mapper, view, detection.centre_px);
    if (pixel.failed) return pixel.failed;
    points.clear();
    if (detection.outline_px.empty()) return std::nullopt;
    std::vector<FloorSample> mapped(detection.outline_px.size());
    mapper.to_floor_batch(detection.outline_px.data(), mapped.size(), view, mapped.data());
    for (const FloorSample& s : mapped) {
      if (!s.ok()) return s.status;
      points.push_back(s.point_m);
    }
    return std::nullopt;
  };
  std::optional<MappingStatus> failed = map_with(configured);
  if (failed && fallback != nullptr && !map_with(*fallback)) {
    failed.reset();
    f.by_camera_model = true;
  }
  if (failed) {
    f.why = "its outline is not all mapped to the floor (" +
            std::string(mapping_status_name(*failed)) + "): size and shape not judged";
    return;
  }
  if (!detection.outline_px.empty()) {
    const FloorShapeMeasure m = measure_floor_polygon(points, view.floor.normal);
    f.from_outline = true;
    f.centre_m = m.centre_m;
    f.area_m2 = m.area_m2;
    f.elongation = m.elongation;
    f.corner_ratio = m.corner_ratio;
  } else {
    f.area_m2 = pixel.area_m2 * detection.pixel_count;
  }
  f.size_m = model.size_of_area(f.area_m2);
  const std::string size_text =
      fmt::format("its size on the floor {} (the mark {} ± {:.0f} %)", mm(f.size_m),
                  mm(model.size_m), model.size_tolerance * 100.0);
  if (detection.partly_hidden) {
    if (f.size_m > hi) {
      f.plausible = false;
      f.why = "partly hidden (" + detection.hidden_by + ") yet larger than the mark: " + size_text;
      return;
    }
    f.why = "partly hidden (" + detection.hidden_by + "): size and shape not judged";
    return;
  }
  if (f.size_m < lo || f.size_m > hi) {
    f.plausible = false;
    f.why = (f.size_m < lo ? "too small: " : "too large: ") + size_text;
    return;
  }
  if (!f.from_outline) {  // the fallback rule judges the size only
    judged_whole();
    return;
  }
  // An outline on the pixel grid is up to a pixel longer or shorter than the mark: far away, where
  // one pixel covers much of the mark, that alone elongates it. The limit grows by that share.
  const double elongation_limit = model.max_elongation * (1.0 + pixel.longer_side_m / model.size_m);
  if (f.elongation > elongation_limit) {
    f.plausible = false;
    f.why = fmt::format(
        "elongated {:.2f} on the floor (at most {:.2f} here: {:.2f} and one pixel of {:.1f} mm): "
        "not a flat mark (a 3-D object's outline stretches away from the camera)",
        f.elongation, elongation_limit, model.max_elongation, pixel.longer_side_m * 1000.0);
    return;
  }
  const double split = model.square_disc_corner_ratio;
  if (model.shape == MarkShape::square && f.corner_ratio < split) {
    f.plausible = false;
    f.why = fmt::format("round on the floor (corner ratio {:.3f}; a square 0.707, a disc 0.564)",
                        f.corner_ratio);
    return;
  }
  // The outline runs along pixel edges, so its farthest point lies up to half a pixel's diagonal
  // beyond the shape's: a small disc's staircase has corners. Its limit grows by that share (a
  // square's ratio only rises with it, so its test needs no allowance).
  const double disc_limit = split + std::sqrt(0.5) * pixel.longer_side_m / std::sqrt(f.area_m2);
  if (model.shape == MarkShape::disc && f.corner_ratio > disc_limit) {
    f.plausible = false;
    f.why = fmt::format(
        "cornered on the floor (corner ratio {:.3f}, at most {:.3f} here; a disc 0.564, a square "
        "0.707)",
        f.corner_ratio, disc_limit);
    return;
  }
  judged_whole();
}

}  // namespace pawprint
