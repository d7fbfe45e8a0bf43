// SPDX-License-Identifier: Apache-2.0
// The raw camera-frame file (".pawframe"): what the simulator and the OPEN-R backend write so that
// a frame can be replayed through `pawprint detect` and the tests bit for bit. Layout (every
// integer little-endian, every real an IEEE-754 binary64 little-endian; see docs/detection.md):
//
//   offset size  field
//        0    8  magic "PAWFRAME" (ASCII, no terminator)
//        8    2  version, u16 = 1
//       10    2  header_bytes, u16 = 64 (pixel data starts here; a later version may append
//                fields before it, a version-1 reader skips them)
//       12    2  width, u16 (1 .. 4096)
//       14    2  height, u16 (1 .. 4096)
//       16    1  format, u8: 0 rgb8, 1 ycbcr_ers7, 2 mono8 (the values of pawprint::PixelFormat)
//       17    3  reserved, zero
//       20    4  row_bytes, u32 = bytes of one image row in the file (3 width for rgb8 and
//                ycbcr_ers7, width for mono8: rows are stored packed)
//       24    8  sequence, u64 (frame counter of the source)
//       32    8  timestamp_s, f64 (capture time on the source's clock)
//       40    8  head tilt_rad, f64
//       48    8  head pan_rad, f64
//       56    8  head nod_rad, f64
//       64       height * row_bytes pixel bytes, top row first. For ycbcr_ers7 each row is the
//                Y row, then the Cr row, then the Cb row (image.hpp), BT.601 full range.
//
// The file size must be exactly header_bytes + height * row_bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "pawprint/core/image.hpp"

namespace pawprint::vision {

inline constexpr char kFrameMagic[8] = {'P', 'A', 'W', 'F', 'R', 'A', 'M', 'E'};
inline constexpr std::uint16_t kFrameFileVersion = 1;
inline constexpr std::size_t kFrameHeaderBytes = 64;
inline constexpr int kFrameMaxSide = 4096;
inline constexpr const char* kFrameFileExtension = ".pawframe";

/// A frame file could not be read or written; the message names the file and the cause.
class FrameFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The file's bytes for `frame` (any PixelFormat; padding in the image's stride is dropped).
std::vector<std::uint8_t> encode_frame(const CameraFrame& frame);
/// Parses file bytes. `label` names the source in error messages. Throws FrameFileError.
CameraFrame decode_frame(const std::uint8_t* data, std::size_t size,
                         const std::string& label = "frame");

void write_frame_file(const std::filesystem::path& file, const CameraFrame& frame);
CameraFrame read_frame_file(const std::filesystem::path& file);

/// True if the file exists and starts with the magic (used to tell raw frames from PNG/JPEG).
bool has_frame_magic(const std::filesystem::path& file);

}  // namespace pawprint::vision
