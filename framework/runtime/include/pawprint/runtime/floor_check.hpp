// SPDX-License-Identifier: Apache-2.0
// The floor check: the one place that decides whether a detection can be the mark, for every
// detector and every mapper. The detection's outline is mapped to the floor through the
// configured mapper and measured there (area, elongation, corners), then held to the config's
// mark model (pawprint/core/mark_model.hpp). A flat mark maps to its true shape; a 3-D object
// (a ball, a box, a cup) maps to a shape stretched away from the camera, and a red region of the
// wrong size to the wrong area. The scheduler calls it after Detector::detect and the
// self-occlusion check; `pawprint locate` prints its verdicts.
//
// The rule, in order (FloorCheck::why says which part decided):
// * the median hue of the detection's coloured pixels inside its outline
//   (pawprint/vision/region_hue.hpp) more than hue_tolerance_deg from the model's colour class:
//   not plausible (a red-orange patch of the mark's size and shape is not a red mark); fewer than
//   kMinColoredPixels coloured pixels: the colour is not judged and the detection is not whole;
// * outline not all mapped, by the mapper nor by the robot description's camera model (the
//   scheduler's fallback when the mapper cannot map, e.g. a lookup table away from its poses):
//   plausible, not whole;
// * partly hidden (Detection::partly_hidden): plausible unless larger than the mark; not whole;
// * size outside size_m × (1 ± size_tolerance): not plausible;
// * elongation above max_elongation × (1 + one pixel's floor length / size_m): not plausible
//   (the limit grows where one pixel covers much of the mark);
// * shape square with a corner ratio below square_disc_corner_ratio, or disc with one above it
//   plus half a pixel's floor diagonal over sqrt(area) (a small disc's pixel staircase has
//   corners): not plausible;
// * otherwise the whole mark.
// A detector without an outline (Detector::reports_outline() false) is judged by the fallback
// rule: its area is its pixel count times the floor area of one pixel at its centre, and only
// the size is judged.
#pragma once

#include <vector>

#include "pawprint/core/detector.hpp"
#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/geometry.hpp"
#include "pawprint/core/mark_model.hpp"

namespace pawprint {

/// The fewest coloured pixels the colour test judges a hue from.
inline constexpr int kMinColoredPixels = 4;

/// Fills `detection.floor`; `frame` is the image `detection` was found in (for its colour). If
/// `mapper` does not map the outline (a lookup table away from its poses), `fallback` (if given)
/// maps it instead, and FloorCheck::by_camera_model says so.
void check_on_floor(Detection& detection, const Image& frame, const FloorMapper& mapper,
                    const ViewGeometry& view, const MarkModel& model,
                    const FloorMapper* fallback = nullptr);

/// The robot description's nominal pinhole camera as a mapper (the ray through the pixel meets
/// the view's floor plane): the floor check's fallback, so that a detection is judged at every
/// head pose, whichever mapper the config has. Not a plugin; not for locating.
class CameraModelMapper final : public FloorMapper {
 public:
  explicit CameraModelMapper(const PinholeIntrinsics& intrinsics) : k_(intrinsics) {}
  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry& view) const override;

 protected:
  void on_configure(const ParamSet&) override {}

 private:
  PinholeIntrinsics k_;
};

/// Area, centroid, elongation and corner ratio of a floor polygon: the measurements the check
/// judges, for points on one plane with normal `normal` (body frame).
struct FloorShapeMeasure {
  double area_m2 = 0.0;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double elongation = 0.0;
  double corner_ratio = 0.0;
};
FloorShapeMeasure measure_floor_polygon(const std::vector<Eigen::Vector3d>& points_m,
                                        const Eigen::Vector3d& normal);

}  // namespace pawprint
