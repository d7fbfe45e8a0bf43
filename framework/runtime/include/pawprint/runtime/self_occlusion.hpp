// SPDX-License-Identifier: Apache-2.0
// Self-occlusion of detections: the one place that marks a detection partly hidden (by the
// robot's own body, from the link shapes posed by the measured joints, or by the image border),
// for every detector. The scheduler calls mark_self_occlusion after Detector::detect.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pawprint/core/detector.hpp"
#include "pawprint/core/image.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {

struct SelfOcclusionSettings {
  /// A detection's pixels are the accepted pixels inside its box grown by this much.
  int grow_px = 2;
  /// One of them touches the silhouette if a silhouette pixel lies within this many pixels
  /// (in u and in v).
  int touch_px = 2;
};

/// The part of the robot seen at pixel (u, v) (a shape name), or "" if none.
using RobotPartAt = std::function<std::string(int u, int v)>;

/// Sets partly_hidden and hidden_by of each detection from `accepted_mask` (mono8, the frame's
/// size, nonzero = accepted by the detector) and the robot's `silhouette` (same size; pixels
/// outside the regions it was computed for are 0). The robot wins over the image edge when both
/// apply. `part_at` names the robot part at a touching silhouette pixel.
void classify_occlusion(std::vector<Detection>& detections, const Image& accepted_mask,
                        const Silhouette& silhouette, const RobotPartAt& part_at,
                        const SelfOcclusionSettings& settings = {});

/// The regions the silhouette is needed in for `detections`: each box grown by
/// grow_px + touch_px, clipped to the image.
std::vector<PixelRect> occlusion_regions(const std::vector<Detection>& detections, int width_px,
                                         int height_px, const SelfOcclusionSettings& settings = {});

/// classify_occlusion with the silhouette of `model`'s link shapes posed by the leg joints of
/// `joints` and `head` (the frame's head angles), seen through the description's intrinsics
/// (scaled to the mask's size), computed only inside occlusion_regions. Does nothing to the
/// robot test if the description has no shapes (the image-edge test still runs).
void mark_self_occlusion(std::vector<Detection>& detections, const Image& accepted_mask,
                         const RobotModel& model, const JointVector& joints, const HeadAngles& head,
                         const SelfOcclusionSettings& settings = {});

/// `detector`'s marks in `frame`, checked with mark_self_occlusion against its accepted mask
/// (a blank one if the detector fills none), the robot at `joints` and the frame's head angles:
/// what the scheduler does with every frame, for the tools and tests that detect as it does.
std::vector<Detection> detect_with_self_occlusion(Detector& detector, const CameraFrame& frame,
                                                  const RobotModel& model,
                                                  const JointVector& joints,
                                                  const SelfOcclusionSettings& settings = {});

}  // namespace pawprint
