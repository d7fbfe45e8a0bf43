// SPDX-License-Identifier: Apache-2.0
// Detection stage: camera frame → marks in pixel coordinates (see image.hpp for the pixel frame).
#pragma once

#include <string>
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
  /// What hides it: "robot: <shape name>" (e.g. "robot: lf_paw") or "image edge"; empty if none.
  std::string hidden_by;
};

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
};

}  // namespace pawprint
