// SPDX-License-Identifier: Apache-2.0
// The shape detector without the plugin shell: the origin report's "shape recognition"
// (its §1.2.2; docs/background.md §8).
//
//  0. The mark colour test over the frame. With the colour gate on (the default), a shape must be
//     mostly mark-coloured, so the search below runs only in the box around the mark-coloured
//     pixels (widened by half its size); a frame without any is done. With the gate off the
//     search covers the whole frame.
//  1. Evidence image: the redness (Cr) or the luma (Y) of the frame, one byte per pixel. On an
//     ERS-7 YCbCr frame both are bands of the frame itself (a view, no copy); on RGB they are
//     computed with the colour model of vision/color.hpp. Gaussian blur.
//  2. Edges: Canny; the frame border is added as an edge (so that a mark cut by the frame still
//     encloses a region) and the edges are dilated by one pixel to close small gaps.
//  3. Shape evidence for every region the edges enclose (a hole contour of the edge image):
//     - square: the polygon approximation has four corners, is convex and fills the region. A
//       square seen in perspective is a trapezoid: still four convex corners (the origin report
//       feared perspective would break shape recognition; it does not). A square partly hidden
//       by something in front of it (the robot's paw) is not convex: its convex hull stands in
//       for it (occluded_square_residual);
//     - disc: an ellipse fitted to the region's outline (away from the frame border) matches it
//       (a disc seen in perspective is an ellipse, which HoughCircles fits poorly), or a Hough
//       circle (cv::HoughCircles, step 4) has its centre in the region.
//  4. Discs whose edges do not close (low contrast, noise): Hough circles that lie in no region
//     are candidates of their own, kept if enough of their outline lies on edges.
//  5. Each shape's visible pixels (the region grown back by the pixel the dilation took, or the
//     rasterised circle, clipped to the frame) give centroid, box and count. With the colour gate
//     on, a shape is kept only if at least gate_min_fraction of its pixels pass the mark colour
//     test. confidence = shape quality (polygon fill, ellipse fit or edge support) × colour
//     fraction when gated; score = confidence × pixel count. Where shapes overlap the higher
//     score wins.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "pawprint/core/detector.hpp"
#include "pawprint/core/image.hpp"
#include "pawprint/vision/mark_color.hpp"

namespace pawprint::hough_shape {

enum class EvidenceChannel : std::uint8_t { redness, luma };

struct HoughShapeSettings {
  EvidenceChannel channel = EvidenceChannel::redness;
  double blur_sigma_px = 1.0;  ///< Gaussian blur (5×5 kernel) before edges; 0 = none
  int canny_high = 60;         ///< Canny upper threshold (lower = half); also HoughCircles' param1
  bool discs = true;
  bool squares = true;
  int min_radius_px = 3;
  int max_radius_px = 45;
  int circle_votes = 12;       ///< HoughCircles accumulator threshold (param2)
  double min_distance_px = 6;  ///< HoughCircles: least distance between circle centres
  int min_area_px = 40;
  int max_area_px = 12000;
  double polygon_epsilon = 0.05;  ///< approxPolyDP tolerance, fraction of the contour's perimeter
  double min_edge_support = 0.6;  ///< lone Hough circles: fraction of the outline on edges
  bool color_gate = true;
  double gate_min_fraction = 0.5;
  int max_marks = 4;
  vision::MarkColor color;
};

class HoughShapeCore {
 public:
  /// Throws std::invalid_argument for settings outside the documented ranges.
  explicit HoughShapeCore(const HoughShapeSettings& settings);

  /// Steps 1–5 on an rgb8 or ycbcr_ers7 image (std::invalid_argument for mono8).
  /// `edge_mask`, if not null, becomes the Canny edges (mono8, 255 = edge).
  std::vector<Detection> detect(const Image& image, Image* edge_mask = nullptr);

  const HoughShapeSettings& settings() const { return settings_; }
  /// cv::HoughCircles with this detector's parameters (the benchmark runs it alone).
  void hough_circles(const cv::Mat& image, std::vector<cv::Vec4f>& circles) const;

 private:
  struct Candidate {
    const char* shape = "";
    int contour = -1;  // index into contours_ (a region), or -1 for a lone Hough circle
    cv::Point2f centre;
    float radius = 0;
    double quality = 0;
  };
  /// Mean distance (px) of the region's outline to its quadrilateral / ellipse, or -1 if the
  /// region is not one.
  double square_residual(const std::vector<cv::Point>& contour, double area, int w, int h) const;
  double occluded_square_residual(const std::vector<cv::Point>& contour, double area, int w,
                                  int h) const;
  double ellipse_residual(const std::vector<cv::Point>& contour, int w, int h) const;
  bool evaluate(const Image& image, const Candidate& c, Detection& out);
  cv::Rect search_region(int w, int h);
  void blur(const cv::Mat& in, cv::Mat& out);
  /// A pixel of an image covering roi_ (0 outside it), by frame coordinates.
  std::uint8_t pixel(const cv::Mat& in_roi, int x, int y) const;
  // The outline of the shape evaluate() accepted (its rows v_min..v_max in roi), with the colour
  // gate grown by the mark-coloured pixels connected to it (Detection::outline_px).
  std::vector<Eigen::Vector2d> outline(const cv::Rect& roi, int v_min, int v_max);

  HoughShapeSettings settings_;
  vision::CompiledMarkColor color_;
  int blur_taps_[3] = {0, 0, 256};  // outer, middle, centre weights of the 5-tap Gaussian
  std::vector<std::uint16_t> tmp_;
  cv::Mat channel_;  // evidence image computed from RGB
  cv::Mat blurred_;
  cv::Rect roi_;         // the search region of the last frame
  cv::Mat edges_;        // Canny edges of roi_
  cv::Mat near_colour_;  // colour mask of roi_ grown by a pixel (gates the accepted mask)
  cv::Mat closed_;       // edges with the frame border, dilated
  cv::Mat region_;       // scratch for rasterising one shape
  cv::Mat color_mask_;   // 1 where the mark colour test passes
  std::vector<cv::Vec4f> circles_;
  std::vector<int> row_hits_;
  std::vector<std::uint16_t> col_hits_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<int> row_first_, row_last_;  // evaluate(): the region's first and last pixel per row
  cv::Mat visited_;                        // outline(): pixels the colour flood has reached
  std::vector<cv::Point> flood_;           // outline(): the flood's stack
  std::vector<cv::Vec4i> hierarchy_;
};

}  // namespace pawprint::hough_shape
