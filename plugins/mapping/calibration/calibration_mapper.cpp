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
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::calibration {
namespace {

enum class IntrinsicsSource { description, params };

struct CalibrationSettings {
  IntrinsicsSource intrinsics = IntrinsicsSource::description;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  int width_px = 208;
  int height_px = 160;
  double k1 = 0.0;
  double k2 = 0.0;
  double max_range_m = 1.0;
  double min_depression_deg = 0.5;
};

class CalibrationMapper final : public FloorMapper {
 public:
  static SettingsSchema<CalibrationSettings> settings_schema() {
    using S = CalibrationSettings;
    SettingsSchema<S> s;
    s.choice("intrinsics", &S::intrinsics,
             {{"description", IntrinsicsSource::description}, {"params", IntrinsicsSource::params}},
             "take fx, fy, cx, cy from the robot description's camera, or from the keys below");
    s.number("fx_px", &S::fx_px, "focal length along u (intrinsics: params)").range(0.0, 1e5);
    s.number("fy_px", &S::fy_px, "focal length along v (intrinsics: params)").range(0.0, 1e5);
    s.number("cx_px", &S::cx_px, "principal point u, pixel-centre convention (intrinsics: params)")
        .range(-1e5, 1e5);
    s.number("cy_px", &S::cy_px, "principal point v, pixel-centre convention (intrinsics: params)")
        .range(-1e5, 1e5);
    s.integer("width_px", &S::width_px, "image width (intrinsics: params)").range(1, 10000);
    s.integer("height_px", &S::height_px, "image height (intrinsics: params)").range(1, 10000);
    s.number("k1", &S::k1, "radial distortion, r² coefficient (0: none)").range(-10.0, 10.0);
    s.number("k2", &S::k2, "radial distortion, r⁴ coefficient").range(-10.0, 10.0);
    s.number("max_range_m", &S::max_range_m,
             "floor points farther than this from the body are not mapped")
        .range(0.01, 100.0);
    s.number("min_depression_deg", &S::min_depression_deg,
             "rays less than this far below the horizon count as above it (grazing rays)")
        .range(0.0, 45.0);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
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
    settings_ = settings_schema().fill(p);
    const CalibrationSettings& s = settings_;
    if (s.intrinsics == IntrinsicsSource::description) {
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
      fx_ = s.fx_px;
      fy_ = s.fy_px;
      cx_ = s.cx_px;
      cy_ = s.cy_px;
      width_ = s.width_px;
      height_ = s.height_px;
      if (fx_ <= 0.0 || fy_ <= 0.0) {
        throw PluginError("intrinsics: params needs fx_px and fy_px > 0");
      }
    }
    const double sin_min_depression = std::sin(s.min_depression_deg * M_PI / 180.0);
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
    const double k1 = settings_.k1, k2 = settings_.k2;
    if (k1 != 0.0 || k2 != 0.0) {
      for (int i = 0; i < 20; ++i) {
        const double r2 = xy.squaredNorm();
        xy = distorted / (1.0 + k1 * r2 + k2 * r2 * r2);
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
    const double max_range_m = settings_.max_range_m;
    if (horizontal.squaredNorm() > max_range_m * max_range_m) return MappingStatus::out_of_range;
    point = p;
    return MappingStatus::ok;
  }

  CalibrationSettings settings_;
  // The camera in use: the robot description's, or the settings' (intrinsics: params).
  double fx_ = 1.0, fy_ = 1.0, cx_ = 0.0, cy_ = 0.0;
  int width_ = 208, height_ = 160;
  double sin2_min_depression_ = 0.0;
};

}  // namespace
}  // namespace pawprint::calibration

PAWPRINT_REGISTER_PLUGIN(pawprint::FloorMapper, pawprint::calibration::CalibrationMapper,
                         "calibration");
