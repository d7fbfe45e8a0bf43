// SPDX-License-Identifier: Apache-2.0
// lookup_table: the seed report's correspondence matrices. Each table (lookup_table.hpp) holds the
// floor point of every pixel at one head pose and stance; the mapper uses the table whose pose
// matches the current one, and reports pose_not_calibrated when none does. Build tables with
// `pawprint build-lut` (docs/mapping.md).
#include <cmath>

#include "lookup_table.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint {
namespace {

class LookupTableMapper final : public FloorMapper {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.required("tables", ParamType::string_list,
               "table files (pawprint build-lut), relative to the config file; one per head pose");
    s.number("head_tolerance_rad", 0.01,
             "a table is used when every head angle is within this of the angle it was built at")
        .range(0.0, 1.0);
    s.number("body_height_tolerance_m", 0.005,
             "... and the floor plane's offset is within this of the table's")
        .range(0.0, 1.0);
    s.number("max_range_m", 1.0, "floor points farther than this from the body are not mapped")
        .range(0.01, 100.0);
    s.choice("interpolation", {"bilinear", "nearest"}, "bilinear",
             "bilinear between the four cells around the point (sub-pixel), or the cell of the "
             "pixel that contains it (the seed report's matrices; coarser, about twice as fast)");
    return s;
  }
  static const char* description() {
    return "per-pixel floor points from tables built in the simulator, one per head pose";
  }

  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry& view) const override {
    FloorPoint out;
    const lut::LookupTable* table = table_for(view);
    if (table == nullptr) {
      out.status = MappingStatus::pose_not_calibrated;
      out.reason = "no lookup table for head (" + std::to_string(view.head.tilt_rad) + ", " +
                   std::to_string(view.head.pan_rad) + ", " + std::to_string(view.head.nod_rad) +
                   ") rad at this body height";
      return out;
    }
    out.status = nearest_ ? map_pixel<true>(table_view(*table), pixel, out.point_m)
                          : map_pixel<false>(table_view(*table), pixel, out.point_m);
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
    const lut::LookupTable* table = table_for(view);  // once for the whole batch
    if (table == nullptr) {
      for (std::size_t i = 0; i < count; ++i) {
        out[i].status = MappingStatus::pose_not_calibrated;
        out[i].point_m.setZero();
      }
      return;
    }
    const TableView t = table_view(*table);
    if (nearest_) {
      for (std::size_t i = 0; i < count; ++i) {
        out[i].status = map_pixel<true>(t, pixels[i], out[i].point_m);
      }
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        out[i].status = map_pixel<false>(t, pixels[i], out[i].point_m);
      }
    }
  }

 protected:
  void on_configure(const ParamSet& p) override {
    tables_.clear();
    for (const std::string& name : p.get_strings("tables")) {
      std::filesystem::path file(name);
      if (file.is_relative()) file = context().config_dir / file;
      try {
        tables_.push_back(lut::LookupTable::read(file));
      } catch (const std::exception& e) {
        throw PluginError(std::string("tables: ") + e.what() +
                          " (build one with `pawprint build-lut`, see docs/mapping.md)");
      }
      if (std::abs(tables_.back().header().floor.normal.z()) < 0.1) {
        throw PluginError("tables: " + file.string() + ": floor normal is nearly horizontal");
      }
    }
    if (tables_.empty()) {
      throw PluginError("tables: give at least one table file (pawprint build-lut --out FILE)");
    }
    head_tolerance_ = p.get_number("head_tolerance_rad");
    height_tolerance_ = p.get_number("body_height_tolerance_m");
    max_range_m_ = p.get_number("max_range_m");
    nearest_ = p.get_string("interpolation") == "nearest";
  }

 private:
  // The table whose head pose and body height match the view's, or null.
  const lut::LookupTable* table_for(const ViewGeometry& view) const {
    for (const lut::LookupTable& t : tables_) {
      const lut::TableHeader& h = t.header();
      if (std::abs(h.head.tilt_rad - view.head.tilt_rad) <= head_tolerance_ &&
          std::abs(h.head.pan_rad - view.head.pan_rad) <= head_tolerance_ &&
          std::abs(h.head.nod_rad - view.head.nod_rad) <= head_tolerance_ &&
          std::abs(h.floor.offset_m - view.floor.offset_m) <= height_tolerance_) {
        return &t;
      }
    }
    return nullptr;
  }

  // A table with what map_pixel needs of it, worked out once per view: its floor plane as
  // z = z0 + dz_dx·x + dz_dy·y, and the squared range limit.
  struct TableView {
    const lut::LookupTable* table = nullptr;
    double z0 = 0.0, dz_dx = 0.0, dz_dy = 0.0, max_range2 = 0.0;
  };
  TableView table_view(const lut::LookupTable& table) const {
    const FloorPlane& f = table.header().floor;  // normal.z() is not ~0 (checked at configure)
    return {&table, f.offset_m / f.normal.z(), -f.normal.x() / f.normal.z(),
            -f.normal.y() / f.normal.z(), max_range_m_ * max_range_m_};
  }

  // The one pixel → floor computation behind to_floor and to_floor_batch (so both give the same
  // answer). `point` is zero unless it returns ok.
  template <bool kNearest>
  static MappingStatus map_pixel(const TableView& t, const Eigen::Vector2d& pixel,
                                 Eigen::Vector3d& point) {
    const lut::Lookup l =
        kNearest ? t.table->nearest(pixel.x(), pixel.y()) : t.table->lookup(pixel.x(), pixel.y());
    const double x = l.x_m, y = l.y_m;
    if (l.status != MappingStatus::ok || x * x + y * y > t.max_range2) {
      point.setZero();
      return l.status != MappingStatus::ok ? l.status : MappingStatus::out_of_range;
    }
    // The table's floor plane gives z; the floor point is reported in the body frame.
    point = Eigen::Vector3d(x, y, t.z0 + t.dz_dx * x + t.dz_dy * y);
    return MappingStatus::ok;
  }

  std::vector<lut::LookupTable> tables_;
  double head_tolerance_ = 0.01;
  double height_tolerance_ = 0.005;
  double max_range_m_ = 1.0;
  bool nearest_ = false;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::FloorMapper, pawprint::LookupTableMapper, "lookup_table");
