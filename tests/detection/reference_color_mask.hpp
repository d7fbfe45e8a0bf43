// SPDX-License-Identifier: Apache-2.0
// The straightforward colour-mask detector, written from the definition in color_mask_core.hpp
// with none of its machinery: the pixel test spelled out per pixel, every window counted pixel by
// pixel (k² work per position), a breadth-first flood fill. The plugin must agree with it exactly.
#pragma once

#include <vector>

#include "pawprint/color_mask/color_mask_core.hpp"

namespace pawprint::reference {

/// The pixel test of mark_color.hpp, per pixel, with q(x) = round(64 x).
bool accepts(const Image& image, int u, int v, const vision::MarkColor& color);

std::vector<Detection> color_mask(const Image& image, const color_mask::ColorMaskSettings& settings,
                                  std::vector<std::uint8_t>* accepted = nullptr);

}  // namespace pawprint::reference
