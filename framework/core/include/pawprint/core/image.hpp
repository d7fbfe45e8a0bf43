// SPDX-License-Identifier: Apache-2.0
// Camera images and frames. Pixel coordinates: u to the right, v down, origin at the centre of the
// top-left pixel (so pixel (0,0) covers [-0.5, 0.5]²), in pixels.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "pawprint/core/types.hpp"

namespace pawprint {

/// How the bytes of an Image are laid out.
enum class PixelFormat : std::uint8_t {
  /// 3 bytes per pixel, R G B, rows top to bottom; stride >= 3 * width.
  rgb8,
  /// The ERS-7's YCbCr layout: bands interleaved by row, as OPEN-R delivers a layer.
  /// Image row v occupies 3 * width bytes: the Y row, then the Cr row, then the Cb row
  /// (OPEN-R band indices Y=0, Cr=1, Cb=2). stride >= 3 * width. Full-range BT.601 values.
  ycbcr_ers7,
  /// 1 byte per pixel (masks, grey images); stride >= width.
  mono8,
};

/// "rgb8", "ycbcr_ers7", "mono8" (the words configs and JSON use).
std::string_view pixel_format_name(PixelFormat format);

/// Bytes in one image row of `format` (without padding).
int row_bytes(PixelFormat format, int width);

/// An owning image buffer. Cheap to move, deep-copied on copy.
struct Image {
  int width = 0;
  int height = 0;
  int stride = 0;  ///< bytes from one image row to the next
  PixelFormat format = PixelFormat::rgb8;
  std::vector<std::uint8_t> data;

  /// An image of the given size and format, zero-filled, with a packed stride.
  static Image make(int width, int height, PixelFormat format);
  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* row(int v) { return data.data() + static_cast<std::size_t>(v) * stride; }
  const std::uint8_t* row(int v) const {
    return data.data() + static_cast<std::size_t>(v) * stride;
  }
};

/// One camera capture.
struct CameraFrame {
  Image image;
  double timestamp_s = 0.0;    ///< capture time on the scheduler's clock
  std::uint64_t sequence = 0;  ///< frame counter of the source
  HeadAngles head;             ///< head joint angles at capture
};

}  // namespace pawprint
