// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pawprint/vision/cv_view.hpp"
#include "pawprint/vision/frame_file.hpp"

namespace pawprint::vision {

namespace {
std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
}  // namespace

CameraFrame read_frame(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ImageIoError(file.string() + ": no such file");
  }
  if (has_frame_magic(file)) {
    try {
      return read_frame_file(file);
    } catch (const FrameFileError& e) {
      throw ImageIoError(e.what());
    }
  }
  cv::Mat mat;
  try {
    mat = cv::imread(file.string(), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw ImageIoError(file.string() + ": cannot decode: " + e.what());
  }
  if (mat.empty()) {
    throw ImageIoError(file.string() + ": not an image OpenCV can decode, nor a raw frame file");
  }
  CameraFrame frame;
  frame.image = image_from_bgr(mat);
  return frame;
}

void write_image(const std::filesystem::path& file, const Image& image) {
  if (image.empty()) throw ImageIoError(file.string() + ": cannot write an empty image");
  if (lower_extension(file) == kFrameFileExtension) {
    CameraFrame frame;
    frame.image = image;
    try {
      write_frame_file(file, frame);
    } catch (const FrameFileError& e) {
      throw ImageIoError(e.what());
    }
    return;
  }
  bool ok = false;
  try {
    ok = cv::imwrite(file.string(), to_bgr(image));
  } catch (const cv::Exception& e) {
    throw ImageIoError(file.string() + ": cannot write: " + e.what());
  }
  if (!ok) throw ImageIoError(file.string() + ": cannot write (unknown extension or I/O error)");
}

}  // namespace pawprint::vision
