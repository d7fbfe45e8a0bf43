// SPDX-License-Identifier: Apache-2.0
// lookup_table: the origin report's correspondence matrices (docs/background.md §8). Each table
// (lookup_table.hpp) holds the
// floor point of every pixel at one head pose and stance; the mapper uses the table whose pose
// matches the current one, and reports pose_not_calibrated when none does. The view it maps in
// differs a little from the one the table was built in (the head servos sag by 0.01-0.016 rad, a
// weight shift tilts the body: within the tolerances), so by default (follow_view) the table
// gives the pixel's ray in the camera, and the view's camera pose and floor place it. Build
// tables with `pawprint build-lut` (docs/mapping.md).
#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define PAWPRINT_LUT_AVX2 1  // x86-64 build: an AVX2 batch kernel, used if the CPU has AVX2
#endif

#include "pawprint/core/errors.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/lookup_table/table.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::lookup_table {
namespace {

enum class Interpolation { bilinear, nearest };

struct LookupTableSettings {
  std::vector<std::string> tables;  ///< required
  double head_tolerance_rad = 0.01;
  double body_height_tolerance_m = 0.005;
  double attitude_tolerance_rad = 0.02;
  double max_range_m = 1.0;
  Interpolation interpolation = Interpolation::bilinear;
  bool follow_view = true;
};

class LookupTableMapper final : public FloorMapper {
 public:
  static SettingsSchema<LookupTableSettings> settings_schema() {
    using S = LookupTableSettings;
    SettingsSchema<S> s;
    s.strings("tables", &S::tables,
              "table files (pawprint build-lut), relative to the config file; one per head pose")
        .require();
    s.number("head_tolerance_rad", &S::head_tolerance_rad,
             "a table is used when every head angle is within this of the angle it was built at")
        .range(0.0, 1.0);
    s.number("body_height_tolerance_m", &S::body_height_tolerance_m,
             "with follow_view false: ... and the floor plane's offset is within this of the "
             "table's (follow_view maps to the measured floor, so any height is followed)")
        .range(0.0, 1.0);
    s.number("attitude_tolerance_rad", &S::attitude_tolerance_rad,
             "with follow_view false: ... and the floor normal (the body's pitch and roll) "
             "within this angle of the table's")
        .range(0.0, 0.5);
    s.number("max_range_m", &S::max_range_m,
             "floor points farther than this from the body are not mapped")
        .range(0.01, 100.0);
    s.choice("interpolation", &S::interpolation,
             {{"bilinear", Interpolation::bilinear}, {"nearest", Interpolation::nearest}},
             "bilinear between the four cells around the point (sub-pixel), or the cell of the "
             "pixel that contains it (the seed report's matrices; coarser; per call about twice as "
             "fast)");
    s.boolean("follow_view", &S::follow_view,
              "map in the view as measured: the table's floor point fixes the pixel's ray in the "
              "camera at the table's head pose (from the robot description), and that ray is "
              "followed from the camera where the measured head angles put it to the floor the "
              "measured stance gives. Within the tolerances the view is not the table's: the "
              "head servos sag 0.01-0.016 rad, a weight shift tilts the body ~0.01 rad, either of "
              "which moves a point 20 cm away by a few mm; false: the table's point as built "
              "(the seed report's matrices)");
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "per-pixel floor points from tables built in the simulator, one per head pose";
  }

  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry& view) const override {
    FloorPoint out;
    const Table* table = table_for(view);
    if (table == nullptr) {
      out.status = MappingStatus::pose_not_calibrated;
      out.reason = "no lookup table for head (" + std::to_string(view.head.tilt_rad) + ", " +
                   std::to_string(view.head.pan_rad) + ", " + std::to_string(view.head.nod_rad) +
                   (settings_.follow_view ? std::string(") rad")
                                          : std::string(") rad at this body height and attitude"));
      return out;
    }
    out.status = nearest_ ? map_pixel<true>(*table, pixel, out.point_m)
                          : map_pixel<false>(*table, pixel, out.point_m);
    if (out.status == MappingStatus::ok && settings_.follow_view)
      out.status = in_view(*table, view, out.point_m);
    switch (out.status) {
      case MappingStatus::ok:
        break;
      case MappingStatus::outside_image:
        out.reason = "pixel is outside the table's image";
        break;
      case MappingStatus::above_horizon:
        out.reason = "the table has no floor point here: the pixel sees above the horizon";
        break;
      case MappingStatus::out_of_range:
        out.reason = "the floor point is farther than max_range_m";
        break;
      default:
        out.reason = "the table has no floor point here: outside the floor region it was built on";
        break;
    }
    return out;
  }

  void to_floor_batch(const Eigen::Vector2d* pixels, std::size_t count, const ViewGeometry& view,
                      FloorSample* out) const override {
    const Table* table = table_for(view);  // once for the whole batch
    if (table == nullptr) {
      for (std::size_t i = 0; i < count; ++i) {
        out[i].status = MappingStatus::pose_not_calibrated;
        out[i].point_m.setZero();
      }
      return;
    }
    if (nearest_) {
      for (std::size_t i = 0; i < count; ++i) {
        out[i].status = map_pixel<true>(*table, pixels[i], out[i].point_m);
      }
    } else {
      std::size_t done = 0;
#ifdef PAWPRINT_LUT_AVX2
      if (avx2_) done = bilinear_batch_avx2(*table, pixels, count, out);
#endif
      for (std::size_t i = done; i < count; ++i) {
        out[i].status = map_pixel<false>(*table, pixels[i], out[i].point_m);
      }
    }
    // As to_floor does, point by point (the same function, so the same bits).
    if (!settings_.follow_view) return;
    for (std::size_t i = 0; i < count; ++i) {
      if (out[i].status == MappingStatus::ok) out[i].status = in_view(*table, view, out[i].point_m);
    }
  }

 protected:
  void on_configure(const ParamSet& p) override {
    settings_ = settings_schema().fill(p);
    tables_.clear();
    max_range2_ = settings_.max_range_m * settings_.max_range_m;
    for (const std::string& name : settings_.tables) {
      std::filesystem::path file(name);
      if (file.is_relative()) file = context().config_dir / file;
      LookupTable cells;
      try {
        cells = LookupTable::read(file);
      } catch (const std::exception& e) {
        throw PluginError(std::string("tables: ") + e.what() +
                          " (build one with `pawprint build-lut`, see docs/mapping.md)");
      }
      if (std::abs(cells.header().floor.normal.z()) < 0.1) {
        throw PluginError("tables: " + file.string() + ": floor normal is nearly horizontal");
      }
      tables_.push_back(make_table(std::move(cells)));
      if (settings_.follow_view) {
        if (!context().robot) {
          throw PluginError(
              "follow_view needs the robot description (where the camera was for each table's "
              "head pose): add `robot: { description: robots/ers7.yaml }` to the config, or set "
              "follow_view: false");
        }
        tables_.back().camera = context().robot->camera_pose(tables_.back().cells.header().head);
      }
    }
    if (tables_.empty()) {
      throw PluginError("tables: give at least one table file (pawprint build-lut --out FILE)");
    }
    nearest_ = settings_.interpolation == Interpolation::nearest;
#ifdef PAWPRINT_LUT_AVX2
    avx2_ = __builtin_cpu_supports("avx2");
#endif
  }

 private:
  // A table with what map_pixel needs of it, worked out once at configure: its floor plane as
  // z = z0 + dz_dx·x + dz_dy·y.
  struct Table {
    LookupTable cells;
    double z0 = 0.0, dz_dx = 0.0, dz_dy = 0.0;
    CameraPose camera;  ///< at the table's head pose (follow_view)
  };
  static Table make_table(LookupTable cells) {
    const FloorPlane f = cells.header().floor;  // normal.z() is not ~0 (checked by the caller)
    return {std::move(cells), f.offset_m / f.normal.z(), -f.normal.x() / f.normal.z(),
            -f.normal.y() / f.normal.z(), CameraPose{}};
  }

  std::vector<HeadAngles> fixed_head_poses() const override {
    std::vector<HeadAngles> poses;
    for (const Table& t : tables_) poses.push_back(t.cells.header().head);
    return poses;
  }

  // The table whose head pose matches the view's and, as built (follow_view off), whose body
  // height and attitude (floor normal) do too, or null. As built the attitude matters: two stances
  // of the same height but another pitch see the floor differently (reach_crouch and
  // reach_stance are both 110 mm high). Following the view, the table only fixes the pixel's ray
  // in the camera and the ray meets the measured floor, so the body's height and attitude are
  // followed, not matched (a robot that a box under its chin left standing 0.021 rad off the
  // stance found no table before).
  const Table* table_for(const ViewGeometry& view) const {
    for (const Table& t : tables_) {
      const TableHeader& h = t.cells.header();
      const double head_tolerance = settings_.head_tolerance_rad;
      if (std::abs(h.head.tilt_rad - view.head.tilt_rad) > head_tolerance ||
          std::abs(h.head.pan_rad - view.head.pan_rad) > head_tolerance ||
          std::abs(h.head.nod_rad - view.head.nod_rad) > head_tolerance)
        continue;
      if (settings_.follow_view) return &t;
      const double normal_cos = h.floor.normal.normalized().dot(view.floor.normal.normalized());
      if (std::abs(h.floor.offset_m - view.floor.offset_m) <= settings_.body_height_tolerance_m &&
          normal_cos >= std::cos(settings_.attitude_tolerance_rad))
        return &t;
    }
    return nullptr;
  }

  // With follow_view: the pixel's ray, camera to the table's floor point, turned from the table's
  // camera into the view's (the camera pose in the body frame depends on the head angles only),
  // met with the view's floor. The point is zeroed unless ok.
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  MappingStatus
  in_view(const Table& t, const ViewGeometry& view, Eigen::Vector3d& point) const {
    const Eigen::Vector3d ray_cam = t.camera.axes.transpose() * (point - t.camera.position_m);
    const auto p = ray_floor_point(view, view.camera.axes * ray_cam);
    if (!p) {  // a ray the view's floor does not meet: a status, never a NaN
      point.setZero();
      return MappingStatus::above_horizon;
    }
    point = *p;
    return MappingStatus::ok;
  }

  // The one pixel → floor computation behind to_floor and to_floor_batch (so both give the same
  // answer). `point` is zero unless it returns ok. Always inlined: a call per pixel would cost
  // about as much as the lookup.
  template <bool kNearest>
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  MappingStatus
  map_pixel(const Table& t, const Eigen::Vector2d& pixel, Eigen::Vector3d& point) const {
    const Lookup l =
        kNearest ? t.cells.nearest(pixel.x(), pixel.y()) : t.cells.lookup(pixel.x(), pixel.y());
    const double x = l.x_m, y = l.y_m;
    if (l.status != MappingStatus::ok || x * x + y * y > max_range2_) {
      point.setZero();
      return l.status != MappingStatus::ok ? l.status : MappingStatus::out_of_range;
    }
    // The table's floor plane gives z; the floor point is reported in the body frame.
    point = Eigen::Vector3d(x, y, t.z0 + t.dz_dx * x + t.dz_dy * y);
    return MappingStatus::ok;
  }

#ifdef PAWPRINT_LUT_AVX2
  // map_pixel<false> for four pixels at a time (docs/background.md §10: <= 5 ns per pixel, which
  // the scalar
  // lookup does not reach). The same operations in the same order and precision as
  // LookupTable::lookup and map_pixel, so each point is bit-for-bit what to_floor gives (a test
  // checks it). A group of four in which any pixel is not ok (outside the image, no floor point,
  // out of range) goes through map_pixel, so statuses come from one place. Returns how many
  // pixels it mapped: a multiple of four; the caller maps the rest.
  __attribute__((target("avx2"))) std::size_t bilinear_batch_avx2(const Table& t,
                                                                  const Eigen::Vector2d* pixels,
                                                                  std::size_t count,
                                                                  FloorSample* out) const {
    const int w = t.cells.width(), h = t.cells.height();
    const __m256d zero = _mm256_setzero_pd(), lo_edge = _mm256_set1_pd(-0.5);
    const __m256d u_edge = _mm256_set1_pd(w - 0.5), v_edge = _mm256_set1_pd(h - 0.5);
    const __m256d u_last = _mm256_set1_pd(w - 1), v_last = _mm256_set1_pd(h - 1);
    const __m128i i_max = _mm_set1_epi32(w - 2), j_max = _mm_set1_epi32(h - 2);
    const __m128i row = _mm_set1_epi32(w);
    const __m256d max_range2 = _mm256_set1_pd(max_range2_);
    const __m256d z0 = _mm256_set1_pd(t.z0),
                  slope = _mm256_setr_pd(t.dz_dx, t.dz_dy, t.dz_dx, t.dz_dy);
    const std::size_t groups = count / 4 * 4;
    for (std::size_t k = 0; k < groups; k += 4) {
      // Eigen::Vector2d is two packed doubles: u0 v0 u1 v1 | u2 v2 u3 v3.
      const __m256d p01 = _mm256_loadu_pd(pixels[k].data());
      const __m256d p23 = _mm256_loadu_pd(pixels[k + 2].data());
      const __m256d u = _mm256_permute4x64_pd(_mm256_unpacklo_pd(p01, p23), 0xD8);
      const __m256d v = _mm256_permute4x64_pd(_mm256_unpackhi_pd(p01, p23), 0xD8);
      // Inside [-0.5, w-0.5] x [-0.5, h-0.5]; NaN compares false.
      const __m256d inside = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(u, lo_edge, _CMP_GE_OQ),
                                                         _mm256_cmp_pd(v, lo_edge, _CMP_GE_OQ)),
                                           _mm256_and_pd(_mm256_cmp_pd(u, u_edge, _CMP_LE_OQ),
                                                         _mm256_cmp_pd(v, v_edge, _CMP_LE_OQ)));
      if (_mm256_movemask_pd(inside) != 0xF) {
        scalar_group(t, pixels + k, out + k);
        continue;
      }
      // As lookup(): clamp to the outermost pixel centres, cell index, fraction.
      const __m256d uc = _mm256_min_pd(u_last, _mm256_max_pd(zero, u));
      const __m256d vc = _mm256_min_pd(v_last, _mm256_max_pd(zero, v));
      const __m128i i = _mm_min_epi32(_mm256_cvttpd_epi32(uc), i_max);
      const __m128i j = _mm_min_epi32(_mm256_cvttpd_epi32(vc), j_max);
      const __m128 fu = _mm256_cvtpd_ps(_mm256_sub_pd(uc, _mm256_cvtepi32_pd(i)));
      const __m128 fv = _mm256_cvtpd_ps(_mm256_sub_pd(vc, _mm256_cvtepi32_pd(j)));
      // Each pixel's corners: (x, y) of cells (i, j), (i+1, j) in one 16-byte load, and of
      // (i, j+1), (i+1, j+1) in another; pixels 0, 1 in xy01's halves, 2, 3 in xy23's.
      alignas(16) int cell[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(cell), _mm_add_epi32(_mm_mullo_epi32(j, row), i));
      const float* base = t.cells.cells();
      const float* next_row = base + 2 * w;
      const __m256 ab01 = _mm256_loadu2_m128(base + 2 * cell[1], base + 2 * cell[0]);
      const __m256 cd01 = _mm256_loadu2_m128(next_row + 2 * cell[1], next_row + 2 * cell[0]);
      const __m256 ab23 = _mm256_loadu2_m128(base + 2 * cell[3], base + 2 * cell[2]);
      const __m256 cd23 = _mm256_loadu2_m128(next_row + 2 * cell[3], next_row + 2 * cell[2]);
      // Per 128-bit half: lo = a c (x y x y), hi = b d.
      const __m256 lo01 = _mm256_shuffle_ps(ab01, cd01, _MM_SHUFFLE(1, 0, 1, 0));
      const __m256 hi01 = _mm256_shuffle_ps(ab01, cd01, _MM_SHUFFLE(3, 2, 3, 2));
      const __m256 lo23 = _mm256_shuffle_ps(ab23, cd23, _MM_SHUFFLE(1, 0, 1, 0));
      const __m256 hi23 = _mm256_shuffle_ps(ab23, cd23, _MM_SHUFFLE(3, 2, 3, 2));
      // Fractions: fu of pixel n in all four lanes of its half.
      const __m256 fu4 = _mm256_set_m128(fu, fu);
      const __m256 fv4 = _mm256_set_m128(fv, fv);
      const __m256 fu01 = _mm256_permutevar8x32_ps(fu4, _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1));
      const __m256 fu23 = _mm256_permutevar8x32_ps(fu4, _mm256_setr_epi32(2, 2, 2, 2, 3, 3, 3, 3));
      const __m256 fv01 = _mm256_permutevar8x32_ps(fv4, _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1));
      const __m256 fv23 = _mm256_permutevar8x32_ps(fv4, _mm256_setr_epi32(2, 2, 2, 2, 3, 3, 3, 3));
      // top bottom per half, then top + fv (bottom - top) in the low two lanes of each half.
      const __m256 tb01 = _mm256_add_ps(lo01, _mm256_mul_ps(fu01, _mm256_sub_ps(hi01, lo01)));
      const __m256 tb23 = _mm256_add_ps(lo23, _mm256_mul_ps(fu23, _mm256_sub_ps(hi23, lo23)));
      const __m256 bt01 = _mm256_shuffle_ps(tb01, tb01, _MM_SHUFFLE(3, 2, 3, 2));
      const __m256 bt23 = _mm256_shuffle_ps(tb23, tb23, _MM_SHUFFLE(3, 2, 3, 2));
      const __m256 r01 = _mm256_add_ps(tb01, _mm256_mul_ps(fv01, _mm256_sub_ps(bt01, tb01)));
      const __m256 r23 = _mm256_add_ps(tb23, _mm256_mul_ps(fv23, _mm256_sub_ps(bt23, tb23)));
      // x0 y0 x1 y1 | x2 y2 x3 y3
      const __m256 xy = _mm256_castpd_ps(_mm256_permute4x64_pd(
          _mm256_castps_pd(_mm256_shuffle_ps(r01, r23, _MM_SHUFFLE(1, 0, 1, 0))), 0xD8));
      // x0 y0 x1 y1 and x2 y2 x3 y3 in double, as map_pixel widens them.
      const __m256d xy01 = _mm256_cvtps_pd(_mm256_castps256_ps128(xy));
      const __m256d xy23 = _mm256_cvtps_pd(_mm256_extractf128_ps(xy, 1));
      // x*x + y*y per pixel (lanes: 0, 2, 1, 3); NaN (a corner without a floor point) is "not
      // within range" here, so such groups also take the scalar path.
      const __m256d r2 = _mm256_hadd_pd(_mm256_mul_pd(xy01, xy01), _mm256_mul_pd(xy23, xy23));
      if (_mm256_movemask_pd(_mm256_cmp_pd(r2, max_range2, _CMP_LE_OQ)) != 0xF) {
        scalar_group(t, pixels + k, out + k);
        continue;
      }
      // z = z0 + dz_dx x + dz_dy y, in that order (lanes: pixels 0, 2, 1, 3).
      const __m256d m01 = _mm256_mul_pd(xy01, slope), m23 = _mm256_mul_pd(xy23, slope);
      const __m256d z = _mm256_add_pd(_mm256_add_pd(z0, _mm256_unpacklo_pd(m01, m23)),
                                      _mm256_unpackhi_pd(m01, m23));
      alignas(32) double zs[4];
      _mm256_store_pd(zs, z);
      FloorSample* o = out + k;
      o[0].status = o[1].status = o[2].status = o[3].status = MappingStatus::ok;
      _mm_storeu_pd(o[0].point_m.data(), _mm256_castpd256_pd128(xy01));
      _mm_storeu_pd(o[1].point_m.data(), _mm256_extractf128_pd(xy01, 1));
      _mm_storeu_pd(o[2].point_m.data(), _mm256_castpd256_pd128(xy23));
      _mm_storeu_pd(o[3].point_m.data(), _mm256_extractf128_pd(xy23, 1));
      o[0].point_m.z() = zs[0];
      o[1].point_m.z() = zs[2];
      o[2].point_m.z() = zs[1];
      o[3].point_m.z() = zs[3];
    }
    return groups;
  }
  void scalar_group(const Table& t, const Eigen::Vector2d* pixels, FloorSample* out) const {
    for (int n = 0; n < 4; ++n) out[n].status = map_pixel<false>(t, pixels[n], out[n].point_m);
  }
#endif

  std::vector<Table> tables_;
  LookupTableSettings settings_;
  double max_range2_ = 1.0;  ///< settings_.max_range_m squared
  bool nearest_ = false;
  bool avx2_ = false;  ///< the CPU has AVX2: bilinear batches use bilinear_batch_avx2
};

}  // namespace
}  // namespace pawprint::lookup_table

PAWPRINT_REGISTER_PLUGIN(pawprint::FloorMapper, pawprint::lookup_table::LookupTableMapper,
                         "lookup_table");
