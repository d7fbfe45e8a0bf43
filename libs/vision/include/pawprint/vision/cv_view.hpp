// SPDX-License-Identifier: Apache-2.0
// pawprint::Image <-> cv::Mat. The views share the Image's bytes (no copy): they are valid while
// the Image lives and is not resized, and writing through a view of a non-const Image changes it.
#pragma once

#include <opencv2/core.hpp>

#include "pawprint/core/image.hpp"

namespace pawprint::vision {

/// The bands of a ycbcr_ers7 row group, in storage order (OPEN-R band indices).
enum class Band : int { y = 0, cr = 1, cb = 2 };

/// rgb8 → CV_8UC3 with channels in R, G, B order (not OpenCV's usual BGR); mono8 → CV_8UC1;
/// ycbcr_ers7 → CV_8UC1 of height × (3 width), the raw row groups. Empty Image → empty Mat.
cv::Mat as_mat(Image& image);
/// Read-only view (OpenCV has no const Mat type: do not write through it).
cv::Mat as_mat(const Image& image);

/// One band of a ycbcr_ers7 image as a height × width CV_8UC1 view whose step is the Image's
/// stride. Throws std::invalid_argument for other formats.
cv::Mat band(const Image& image, Band which);

/// A copy of an 8-bit Mat as an Image: CV_8UC1 → mono8; CV_8UC3 (BGR) and CV_8UC4 (BGRA) → rgb8.
/// Throws std::invalid_argument for other types.
Image image_from_bgr(const cv::Mat& mat);
/// The Image as a new BGR (CV_8UC3) or grey (CV_8UC1, for mono8) Mat, for OpenCV's writers and
/// windows; ycbcr_ers7 is converted with the colour model of color.hpp.
cv::Mat to_bgr(const Image& image);

}  // namespace pawprint::vision
