// SPDX-License-Identifier: Apache-2.0
// Drawing detections for people: `pawprint detect --overlay`, test failure artefacts.
#pragma once

#include <vector>

#include "pawprint/core/detector.hpp"
#include "pawprint/core/image.hpp"

namespace pawprint::vision {

/// An rgb8 copy of `frame` (any format; mono8 drawn as grey), enlarged `scale` times with
/// nearest-neighbour pixels, with each detection drawn: its bounding box (best in green, the
/// others in yellow), a cross at its sub-pixel centre and "#rank shape confidence". Pixel centres
/// map as u' = (u + 0.5) scale - 0.5, so the cross sits on the reported centre.
Image draw_detections(const Image& frame, const std::vector<Detection>& detections, int scale = 1);

}  // namespace pawprint::vision
