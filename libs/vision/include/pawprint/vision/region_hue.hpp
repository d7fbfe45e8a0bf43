// SPDX-License-Identifier: Apache-2.0
// The hue of a detection's region: what the floor check's colour test (the mark model's `color:`,
// pawprint/core/mark_model.hpp) judges. Hue is the HSV hue in degrees (0 red, 60 yellow,
// 120 green, 240 blue) of each pixel's R, G, B (an ERS-7 YCbCr frame's pixels converted through
// color.hpp). Only two kinds of pixel are left out: those of HSV saturation below min_saturation
// (a grey floor, glare and the robot's white shell carry no hue) and those on the outline's rim,
// which the camera blends with the floor. The median is robust to noise and to a highlight.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "pawprint/core/image.hpp"

namespace pawprint::vision {

struct RegionHue {
  int pixels = 0;           ///< pixels the median was taken over (coloured, inside, off the rim)
  double offset_deg = 0.0;  ///< their median hue minus the reference hue, wrapped to (-180, 180]
};

/// The pixels whose centres lie inside `outline_px` (a closed polygon in pixel coordinates, the
/// convention of pawprint/core/detector.hpp) and whose 4 neighbours' centres do too; if the
/// region is too thin to have such pixels, every pixel inside it. Without an outline, the 3 × 3
/// pixels around `centre_px`. Hues are measured against `reference_hue_deg`, so that the median of
/// hues on both sides of 0 (red) is taken without a wrap. Throws std::invalid_argument for a mono8
/// image.
RegionHue region_hue(const Image& image, const std::vector<Eigen::Vector2d>& outline_px,
                     const Eigen::Vector2d& centre_px, double reference_hue_deg,
                     double min_saturation);

}  // namespace pawprint::vision
