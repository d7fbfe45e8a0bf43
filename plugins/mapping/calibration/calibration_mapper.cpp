// SPDX-License-Identifier: Apache-2.0
// calibration: the camera-model mapper. A pixel becomes a ray through a pinhole camera (with
// optional radial distortion) placed at the camera pose of the current head angles; the floor
// point is where that ray meets the floor plane of the current stance. Because both come from the
// live kinematics (ViewGeometry), it works for any head pose, not only the one it was calibrated
// in. (The origin report's §3 treats (M·T)^-1 as mapping a pixel to a point; it maps it to a ray:
// docs/background.md §8.)
#include <cmath>
#include <optional>

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint {
namespace {

class CalibrationMapper final : public FloorMapper {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.choice("intrinsics", {"description", "params"}, "description",
             "take fx, fy, cx, cy from the robot description's camera, or from the keys below");
    s.number("fx_px", 0.0, "focal length along u (intrinsics: params)").range(0.0, 1e5);
    s.number("fy_px", 0.0, "focal length along v (intrinsics: params)").range(0.0, 1e5);
    s.number("cx_px", 0.0, "principal point u, pixel-centre convention (intrinsics: params)")
        .range(-1e5, 1e5);
    s.number("cy_px", 0.0, "principal point v, pixel-centre convention (intrinsics: params)")
        .range(-1e5, 1e5);
    s.integer("width_px", 208, "image width (intrinsics: params)").range(1, 10000);
    s.integer("height_px", 160, "image height (intrinsics: params)").range(1, 10000);
    s.number("k1", 0.0, "radial distortion, r² coefficient (0: none)").range(-10.0, 10.0);
    s.number("k2", 0.0, "radial distortion, r⁴ coefficient").range(-10.0, 10.0);
    s.number("max_range_m", 1.0, "floor points farther than this from the body are not mapped")
        .range(0.01, 100.0);
    s.number("min_depression_deg", 0.5,
             "rays less than this far below the horizon count as above it (grazing rays)")
        .range(0.0, 45.0);
    return s;
  }
  static const char* description() {
    return "pinhole camera model at the live head pose, ray intersected with the stance's floor";
  }

  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry& view) const override {
    FloorPoint out;
    out.status = map_pixel(pixel, view, out.point_m);
    switch (out.status) {
      case MappingStatus::ok:
        break;
      case MappingStatus::outside_image:
        out.reason = "pixel is outside the " + std::to_string(width_) + "x" +
                     std::to_string(height_) + " image";
        break;
      case MappingStatus::above_horizon:
        out.reason = "the pixel's ray does not go down to the floor (at or above the horizon)";
        break;
      default:
        out.reason = "the floor point is farther than max_range_m";
        break;
    }
    return out;
  }

  void to_floor_batch(const Eigen::Vector2d* pixels, std::size_t count, const ViewGeometry& view,
                      FloorSample* out) const override {
    for (std::size_t i = 0; i < count; ++i) {
      out[i].status = map_pixel(pixels[i], view, out[i].point_m);
    }
  }

 protected:
  void on_configure(const ParamSet& p) override {
    if (p.get_string("intrinsics") == "description") {
      if (!context().robot) {
        throw PluginError(
            "intrinsics: description needs a robot description; add `robot: { description: "
            "robots/ers7.yaml }` to the config, or set intrinsics: params");
      }
      const PinholeIntrinsics& k = context().robot->camera().intrinsics();
      fx_ = k.fx_px;
      fy_ = k.fy_px;
      cx_ = k.cx_px;
      cy_ = k.cy_px;
      width_ = k.width_px;
      height_ = k.height_px;
    } else {
      fx_ = p.get_number("fx_px");
      fy_ = p.get_number("fy_px");
      cx_ = p.get_number("cx_px");
      cy_ = p.get_number("cy_px");
      width_ = static_cast<int>(p.get_int("width_px"));
      height_ = static_cast<int>(p.get_int("height_px"));
      if (fx_ <= 0.0 || fy_ <= 0.0) {
        throw PluginError("intrinsics: params needs fx_px and fy_px > 0");
      }
    }
    k1_ = p.get_number("k1");
    k2_ = p.get_number("k2");
    max_range_m_ = p.get_number("max_range_m");
    const double sin_min_depression = std::sin(p.get_number("min_depression_deg") * M_PI / 180.0);
    sin2_min_depression_ = sin_min_depression * sin_min_depression;
  }

 private:
  // The one pixel → floor computation behind to_floor and to_floor_batch (so both give the same
  // answer). `point` is zero unless it returns ok.
  MappingStatus map_pixel(const Eigen::Vector2d& pixel, const ViewGeometry& view,
                          Eigen::Vector3d& point) const {
    point.setZero();
    if (!(pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() <= width_ - 0.5 &&
          pixel.y() <= height_ - 0.5)) {
      return MappingStatus::outside_image;
    }
    // Normalised image coordinates, undistorted by fixed-point iteration (converges for the
    // mild distortion of a small camera; skipped when k1 = k2 = 0).
    const Eigen::Vector2d distorted((pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_);
    Eigen::Vector2d xy = distorted;
    if (k1_ != 0.0 || k2_ != 0.0) {
      for (int i = 0; i < 20; ++i) {
        const double r2 = xy.squaredNorm();
        xy = distorted / (1.0 + k1_ * r2 + k2_ * r2 * r2);
      }
    }
    // The ray's direction, not normalised: the tests below compare squares instead.
    const Eigen::Vector3d ray = view.camera.axes * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
    const Eigen::Vector3d& n = view.floor.normal;
    // down / |ray| is the sine of the ray's depression below the horizon.
    const double down = -n.dot(ray);
    if (down <= 0.0 || down * down <= sin2_min_depression_ * ray.squaredNorm()) {
      return MappingStatus::above_horizon;
    }
    const std::optional<Eigen::Vector3d> hit = ray_floor_point(view, ray);
    if (!hit) return MappingStatus::above_horizon;
    const Eigen::Vector3d& p = *hit;
    const Eigen::Vector3d horizontal = p - n * n.dot(p);
    if (horizontal.squaredNorm() > max_range_m_ * max_range_m_) return MappingStatus::out_of_range;
    point = p;
    return MappingStatus::ok;
  }

  double fx_ = 1.0, fy_ = 1.0, cx_ = 0.0, cy_ = 0.0, k1_ = 0.0, k2_ = 0.0;
  int width_ = 208, height_ = 160;
  double max_range_m_ = 1.0;
  double sin2_min_depression_ = 0.0;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::FloorMapper, pawprint::CalibrationMapper, "calibration");
