// SPDX-License-Identifier: Apache-2.0
// Reading and writing frames and images: PNG/JPEG (and whatever else OpenCV decodes) through
// OpenCV, raw ERS-7 frames through frame_file.hpp.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "pawprint/core/image.hpp"

namespace pawprint::vision {

/// An image could not be read, decoded or written; the message names the file.
class ImageIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a frame: a raw frame file (recognised by its magic, whatever the extension) keeps its
/// format and metadata; any other file is decoded by OpenCV into rgb8 (grey and 16-bit images are
/// converted to 8-bit RGB, alpha dropped) with zero metadata. Throws ImageIoError (FrameFileError
/// is translated) when the file is missing or cannot be decoded.
CameraFrame read_frame(const std::filesystem::path& file);

/// Writes `image` as the format its extension names (.png, .jpg, .jpeg, ..., or .pawframe for a raw
/// frame, keeping the format). rgb8 and ycbcr_ers7 are written as colour, mono8 as grey.
/// Throws ImageIoError.
void write_image(const std::filesystem::path& file, const Image& image);

}  // namespace pawprint::vision
