// SPDX-License-Identifier: Apache-2.0
// Pictures of a simulation: the head view and a third-person view side by side, as PNG.
#pragma once

#include <filesystem>

#include "pawprint/core/image.hpp"
#include "pawprint/sim/simulator.hpp"

namespace pawprint::sim {

/// Head view scaled up (nearest neighbour) to the third-person view's height, then the
/// third-person view, in one RGB8 image.
Image side_by_side(Simulator& sim, int third_width_px, int third_height_px);

/// Writes an image as PNG (pawprint_vision). Throws vision::ImageIoError on failure.
void write_png(const std::filesystem::path& file, const Image& rgb);

}  // namespace pawprint::sim
