// SPDX-License-Identifier: Apache-2.0
// Detection stage: camera frame → marks in pixel coordinates (see image.hpp for the pixel frame).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/image.hpp"
#include "pawprint/core/plugin.hpp"

namespace pawprint {

/// Inclusive pixel bounds.
struct PixelBox {
  int u_min = 0;
  int v_min = 0;
  int u_max = -1;
  int v_max = -1;
};

/// What the floor check (pawprint/runtime/floor_check.hpp) made of a detection: its outline mapped
/// to the floor and held to the config's mark model (pawprint/core/mark_model.hpp). Filled by the
/// scheduler, for every detector, when the config has a `mark:` section.
struct FloorCheck {
  bool checked = false;       ///< false: no check ran (no mark model, mapper or view)
  bool plausible = true;      ///< may be the mark: not rejected by its size or shape on the floor
  bool whole = false;         ///< the whole mark: size and shape judged and within the model
  bool from_outline = false;  ///< judged from the detector's outline (else from its pixel count)
  /// Mapped through the robot description's camera model, the configured mapper not mapping it.
  bool by_camera_model = false;
  /// Centroid of the outline's floor polygon (body frame); valid when the outline was mapped.
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double area_m2 = 0.0;  ///< area on the floor
  double size_m =
      0.0;  ///< the model shape's size of that area (a square's side, a disc's diameter)
  double elongation = 0.0;  ///< sqrt of the floor polygon's principal second moments' ratio (≥ 1)
  /// Farthest outline point from the centroid over sqrt(area): 0.707 for a square, 0.564 for a
  /// disc.
  double corner_ratio = 0.0;
  /// The colour test (the mark model's `color:`): whether it judged the detection's hue (not for
  /// `any`, nor with too few coloured pixels), their median HSV hue in degrees [0, 360) and how
  /// many pixels it was taken over.
  bool color_judged = false;
  double hue_deg = 0.0;
  int colored_pixels = 0;
  std::string why;  ///< why not plausible, or why not judged whole; empty for a whole mark
};

/// Detection::hidden_by's prefix when a part of the robot hides the mark.
inline constexpr std::string_view kHiddenByRobotPrefix = "robot: ";
/// Whether a Detection::hidden_by names a part of the robot.
inline bool hidden_by_robot(std::string_view hidden_by) {
  return hidden_by.substr(0, kHiddenByRobotPrefix.size()) == kHiddenByRobotPrefix;
}

struct Detection {
  Eigen::Vector2d centre_px{0.0, 0.0};  ///< sub-pixel centre of the mark (u right, v down)
  PixelBox box;                         ///< bounding box of the mark's accepted pixels
  int pixel_count = 0;                  ///< accepted pixels belonging to the mark
  double score = 0.0;                   ///< detector-specific evidence; larger is better
  double confidence = 0.0;              ///< in [0, 1]
  std::string shape;                    ///< "disc", "square", or "" when the detector doesn't say
  /// Part of the mark may be hidden, so its centre and size are not to be trusted: its accepted
  /// pixels touch the robot's own silhouette, or its box touches the image border. Filled for
  /// every detector by the scheduler (pawprint/runtime/self_occlusion.hpp), not by the plugin.
  bool partly_hidden = false;
  /// What hides it: "robot: <shape name>" (e.g. "robot: lf_paw", see hidden_by_robot) or
  /// "image edge"; empty if none.
  std::string hidden_by;
  /// The accepted region's outline: a closed polygon (either orientation, last vertex joined to
  /// the first) on pixel edges, e.g. (u - 0.5, v - 0.5) for the top-left corner of pixel (u, v);
  /// empty if the detector does not report one (Detector::reports_outline()).
  std::vector<Eigen::Vector2d> outline_px;
  FloorCheck floor;  ///< filled by the scheduler (see FloorCheck)
};

/// The outline of a region that is one run of pixels per row: rows v_first, v_first + 1, ...
/// spanning u = first[i] .. last[i] (inclusive). The polygon follows the runs' left ends down and
/// their right ends up, with a vertex only where a run's end moves. For detectors filling
/// Detection::outline_px.
std::vector<Eigen::Vector2d> outline_of_row_runs(int v_first, const std::vector<int>& first,
                                                 const std::vector<int>& last);

class Detector : public Plugin {
 public:
  static constexpr const char* kStage = "detection";
  /// Finds marks in `frame`, best first; an empty list when there is none (not an error).
  /// Called on the scheduler thread each time a new frame arrives. Must be deterministic: the
  /// same frame gives the same result. Must accept both rgb8 and ycbcr_ers7 frames, or throw
  /// PluginError for a format it does not support.
  /// If `accepted_mask` is not null it is filled with a mono8 image of the frame's size: 255 where
  /// a pixel passed the detector's colour/edge test, 0 elsewhere (for tuning by eye).
  virtual std::vector<Detection> detect(const CameraFrame& frame, Image* accepted_mask) = 0;
  /// True if detect() fills every Detection's outline_px. Without an outline the floor check
  /// judges a detection only by its size, from its pixel count (a warning at load says so).
  virtual bool reports_outline() const { return false; }
};

}  // namespace pawprint
