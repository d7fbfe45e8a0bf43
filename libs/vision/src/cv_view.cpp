// SPDX-License-Identifier: Apache-2.0
#include "pawprint/vision/cv_view.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "pawprint/vision/color.hpp"

namespace pawprint::vision {

namespace {
int mat_type(PixelFormat format) { return format == PixelFormat::rgb8 ? CV_8UC3 : CV_8UC1; }
int mat_cols(const Image& image) {
  return image.format == PixelFormat::ycbcr_ers7 ? 3 * image.width : image.width;
}
}  // namespace

cv::Mat as_mat(Image& image) {
  if (image.empty()) return {};
  return cv::Mat(image.height, mat_cols(image), mat_type(image.format), image.data.data(),
                 static_cast<std::size_t>(image.stride));
}

cv::Mat as_mat(const Image& image) {
  if (image.empty()) return {};
  // OpenCV takes a non-const pointer; the header documents that this view is read-only.
  return cv::Mat(image.height, mat_cols(image), mat_type(image.format),
                 const_cast<std::uint8_t*>(image.data.data()),
                 static_cast<std::size_t>(image.stride));
}

cv::Mat band(const Image& image, Band which) {
  if (image.format != PixelFormat::ycbcr_ers7) {
    throw std::invalid_argument("band(): the image is not ycbcr_ers7");
  }
  if (image.empty()) return {};
  auto* base = const_cast<std::uint8_t*>(image.data.data()) +
               static_cast<std::size_t>(which) * static_cast<std::size_t>(image.width);
  return cv::Mat(image.height, image.width, CV_8UC1, base, static_cast<std::size_t>(image.stride));
}

Image image_from_bgr(const cv::Mat& mat) {
  if (mat.depth() != CV_8U) throw std::invalid_argument("image_from_bgr: 8-bit images only");
  if (mat.channels() == 1) {
    Image out = Image::make(mat.cols, mat.rows, PixelFormat::mono8);
    for (int v = 0; v < mat.rows; ++v) std::copy_n(mat.ptr<std::uint8_t>(v), mat.cols, out.row(v));
    return out;
  }
  if (mat.channels() != 3 && mat.channels() != 4) {
    throw std::invalid_argument("image_from_bgr: 1, 3 or 4 channels only");
  }
  Image out = Image::make(mat.cols, mat.rows, PixelFormat::rgb8);
  cv::Mat dst = as_mat(out);
  cv::cvtColor(mat, dst, mat.channels() == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_BGRA2RGB);
  return out;
}

cv::Mat to_bgr(const Image& image) {
  if (image.empty()) return {};
  if (image.format == PixelFormat::mono8) return as_mat(image).clone();
  const Image rgb = to_rgb8(image);
  cv::Mat out;
  cv::cvtColor(as_mat(rgb), out, cv::COLOR_RGB2BGR);
  return out;
}

}  // namespace pawprint::vision
