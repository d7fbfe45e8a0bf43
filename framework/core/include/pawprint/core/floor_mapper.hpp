// SPDX-License-Identifier: Apache-2.0
// Mapping stage: a pixel and the current view geometry → the floor point it sees, in the body
// frame (metres), or the reason there is none.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/geometry.hpp"
#include "pawprint/core/plugin.hpp"
#include "pawprint/core/types.hpp"

namespace pawprint {

enum class MappingStatus {
  ok,
  above_horizon,        ///< the pixel's ray never meets the floor
  out_of_range,         ///< the floor point is farther than the mapper's configured range
  outside_image,        ///< the pixel is not inside the image
  pose_not_calibrated,  ///< a table-based mapper has no table for this head pose
};
std::string_view mapping_status_name(MappingStatus status);

struct FloorPoint {
  MappingStatus status = MappingStatus::ok;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< body frame; valid only when ok()
  std::string reason;                                 ///< human-readable when not ok()
  bool ok() const { return status == MappingStatus::ok; }
};

/// One pixel's result in a batch: like FloorPoint without the reason text (building strings
/// would cost more than the mapping; mapping_status_name() names the status, and to_floor() on
/// the same pixel gives the full reason).
struct FloorSample {
  MappingStatus status = MappingStatus::ok;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< body frame; valid only when ok()
  bool ok() const { return status == MappingStatus::ok; }
};

class FloorMapper : public Plugin {
 public:
  static constexpr const char* kStage = "mapping";
  /// Maps pixel (u right, v down, pixels) seen under `view` to the floor. Never throws for a
  /// pixel or pose it cannot map: that is a status. Called on the scheduler thread.
  virtual FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry& view) const = 0;

  /// Maps `count` pixels seen under the same `view` into `out[0..count)`, with the same status
  /// and point as to_floor() gives for each. For many pixels at once (tables, surveys, dense
  /// masks): a mapper overrides it to do the per-view work (pose match, camera matrix) once. The
  /// default calls to_floor() per pixel.
  virtual void to_floor_batch(const Eigen::Vector2d* pixels, std::size_t count,
                              const ViewGeometry& view, FloorSample* out) const {
    for (std::size_t i = 0; i < count; ++i) {
      const FloorPoint p = to_floor(pixels[i], view);
      out[i].status = p.status;
      out[i].point_m = p.point_m;
    }
  }

  /// The only head poses this mapper maps from (a table-based mapper: its tables' poses), or
  /// empty if it maps from any pose. The reach zone sees only from these, and locate_mark goes
  /// to them instead of centring the head.
  virtual std::vector<HeadAngles> fixed_head_poses() const { return {}; }
};

}  // namespace pawprint
