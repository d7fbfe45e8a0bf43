// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/frame_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

namespace pawprint::vision {

static_assert(std::numeric_limits<double>::is_iec559, "frame files store IEEE-754 doubles");

namespace {

// Explicit byte order, so that files move between the robot, the simulator and any host.
void put_u16(std::vector<std::uint8_t>& out, std::size_t at, std::uint16_t x) {
  out[at] = static_cast<std::uint8_t>(x & 0xff);
  out[at + 1] = static_cast<std::uint8_t>(x >> 8);
}
void put_u32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) out[at + i] = static_cast<std::uint8_t>(x >> (8 * i));
}
void put_u64(std::vector<std::uint8_t>& out, std::size_t at, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) out[at + i] = static_cast<std::uint8_t>(x >> (8 * i));
}
void put_f64(std::vector<std::uint8_t>& out, std::size_t at, double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  put_u64(out, at, bits);
}
std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t get_u32(const std::uint8_t* p) {
  std::uint32_t x = 0;
  for (int i = 0; i < 4; ++i) x |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return x;
}
std::uint64_t get_u64(const std::uint8_t* p) {
  std::uint64_t x = 0;
  for (int i = 0; i < 8; ++i) x |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return x;
}
double get_f64(const std::uint8_t* p) {
  const std::uint64_t bits = get_u64(p);
  double x = 0.0;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

int packed_row_bytes(PixelFormat format, int width) {
  return format == PixelFormat::mono8 ? width : 3 * width;
}

}  // namespace

std::vector<std::uint8_t> encode_frame(const CameraFrame& frame) {
  const Image& im = frame.image;
  if (im.width < 1 || im.height < 1 || im.width > kFrameMaxSide || im.height > kFrameMaxSide) {
    throw FrameFileError("frame file: image size " + std::to_string(im.width) + "x" +
                         std::to_string(im.height) + " is outside 1.." +
                         std::to_string(kFrameMaxSide));
  }
  const int rb = packed_row_bytes(im.format, im.width);
  if (im.stride < rb || im.data.size() < static_cast<std::size_t>(im.stride) * (im.height - 1) +
                                             static_cast<std::size_t>(rb)) {
    throw FrameFileError("frame file: the image buffer is smaller than its size says");
  }
  std::vector<std::uint8_t> out(kFrameHeaderBytes + static_cast<std::size_t>(rb) * im.height, 0);
  std::memcpy(out.data(), kFrameMagic, sizeof kFrameMagic);
  put_u16(out, 8, kFrameFileVersion);
  put_u16(out, 10, static_cast<std::uint16_t>(kFrameHeaderBytes));
  put_u16(out, 12, static_cast<std::uint16_t>(im.width));
  put_u16(out, 14, static_cast<std::uint16_t>(im.height));
  out[16] = static_cast<std::uint8_t>(im.format);
  put_u32(out, 20, static_cast<std::uint32_t>(rb));
  put_u64(out, 24, frame.sequence);
  put_f64(out, 32, frame.timestamp_s);
  put_f64(out, 40, frame.head.tilt_rad);
  put_f64(out, 48, frame.head.pan_rad);
  put_f64(out, 56, frame.head.nod_rad);
  for (int v = 0; v < im.height; ++v) {
    std::memcpy(out.data() + kFrameHeaderBytes + static_cast<std::size_t>(rb) * v, im.row(v),
                static_cast<std::size_t>(rb));
  }
  return out;
}

CameraFrame decode_frame(const std::uint8_t* data, std::size_t size, const std::string& label) {
  auto fail = [&](const std::string& why) { return FrameFileError(label + ": " + why); };
  if (size < kFrameHeaderBytes)
    throw fail("too short for a frame header (" + std::to_string(size) + " bytes)");
  if (std::memcmp(data, kFrameMagic, sizeof kFrameMagic) != 0) {
    throw fail("not a Pawprint frame file (bad magic)");
  }
  const std::uint16_t version = get_u16(data + 8);
  if (version != kFrameFileVersion) {
    throw fail("frame file version " + std::to_string(version) +
               " is not supported (this build reads version " + std::to_string(kFrameFileVersion) +
               ")");
  }
  const std::size_t header = get_u16(data + 10);
  const int width = get_u16(data + 12);
  const int height = get_u16(data + 14);
  const std::uint8_t format_byte = data[16];
  const std::uint32_t rb = get_u32(data + 20);
  if (header < kFrameHeaderBytes) throw fail("header_bytes " + std::to_string(header) + " < 64");
  if (width < 1 || height < 1 || width > kFrameMaxSide || height > kFrameMaxSide) {
    throw fail("image size " + std::to_string(width) + "x" + std::to_string(height) +
               " is outside 1.." + std::to_string(kFrameMaxSide));
  }
  if (format_byte > static_cast<std::uint8_t>(PixelFormat::mono8)) {
    throw fail("unknown pixel format " + std::to_string(format_byte));
  }
  const auto format = static_cast<PixelFormat>(format_byte);
  if (rb != static_cast<std::uint32_t>(packed_row_bytes(format, width))) {
    throw fail("row_bytes " + std::to_string(rb) + " does not match width " +
               std::to_string(width) + " and the pixel format");
  }
  const std::size_t expected = header + static_cast<std::size_t>(rb) * height;
  if (size != expected) {
    throw fail("file has " + std::to_string(size) + " bytes, the header says " +
               std::to_string(expected));
  }
  CameraFrame frame;
  frame.sequence = get_u64(data + 24);
  frame.timestamp_s = get_f64(data + 32);
  frame.head.tilt_rad = get_f64(data + 40);
  frame.head.pan_rad = get_f64(data + 48);
  frame.head.nod_rad = get_f64(data + 56);
  frame.image = Image::make(width, height, format);
  for (int v = 0; v < height; ++v) {
    std::memcpy(frame.image.row(v), data + header + static_cast<std::size_t>(rb) * v, rb);
  }
  return frame;
}

void write_frame_file(const std::filesystem::path& file, const CameraFrame& frame) {
  const std::vector<std::uint8_t> bytes = encode_frame(frame);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw FrameFileError(file.string() + ": cannot open for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw FrameFileError(file.string() + ": write failed");
}

CameraFrame read_frame_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FrameFileError(file.string() + ": cannot open");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return decode_frame(bytes.data(), bytes.size(), file.string());
}

bool has_frame_magic(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[sizeof kFrameMagic] = {};
  if (!in.read(magic, sizeof magic)) return false;
  return std::memcmp(magic, kFrameMagic, sizeof magic) == 0;
}

}  // namespace pawprint::vision
