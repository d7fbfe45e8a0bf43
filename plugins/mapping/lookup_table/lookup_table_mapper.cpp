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
    return s;
  }
  static const char* description() {
    return "per-pixel floor points from tables built in the simulator, one per head pose";
  }

  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry& view) const override {
    FloorPoint out;
    const lut::LookupTable* table = nullptr;
    for (const lut::LookupTable& t : tables_) {
      const lut::TableHeader& h = t.header();
      if (std::abs(h.head.tilt_rad - view.head.tilt_rad) <= head_tolerance_ &&
          std::abs(h.head.pan_rad - view.head.pan_rad) <= head_tolerance_ &&
          std::abs(h.head.nod_rad - view.head.nod_rad) <= head_tolerance_ &&
          std::abs(h.floor.offset_m - view.floor.offset_m) <= height_tolerance_) {
        table = &t;
        break;
      }
    }
    if (table == nullptr) {
      out.status = MappingStatus::pose_not_calibrated;
      out.reason = "no lookup table for head (" + std::to_string(view.head.tilt_rad) + ", " +
                   std::to_string(view.head.pan_rad) + ", " + std::to_string(view.head.nod_rad) +
                   ") rad at this body height";
      return out;
    }
    const lut::Lookup l = table->lookup(pixel.x(), pixel.y());
    out.status = l.status;
    switch (l.status) {
      case MappingStatus::ok:
        break;
      case MappingStatus::outside_image:
        out.reason = "pixel is outside the table's image";
        return out;
      case MappingStatus::above_horizon:
        out.reason = "the table has no floor point here: the pixel sees above the horizon";
        return out;
      default:
        out.reason = "the table has no floor point here: outside the floor region it was built on";
        return out;
    }
    // The table's floor plane gives z; the floor point is reported in the body frame.
    const FloorPlane& f = table->header().floor;
    const double z = (f.offset_m - f.normal.x() * l.x_m - f.normal.y() * l.y_m) / f.normal.z();
    out.point_m = Eigen::Vector3d(l.x_m, l.y_m, z);
    if (out.point_m.x() * out.point_m.x() + out.point_m.y() * out.point_m.y() >
        max_range_m_ * max_range_m_) {
      out.status = MappingStatus::out_of_range;
      out.reason = "the floor point is farther than max_range_m";
    }
    return out;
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
  }

 private:
  std::vector<lut::LookupTable> tables_;
  double head_tolerance_ = 0.01;
  double height_tolerance_ = 0.005;
  double max_range_m_ = 1.0;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::FloorMapper, pawprint::LookupTableMapper, "lookup_table");
