// SPDX-License-Identifier: Apache-2.0
// The lookup-table file of the `lookup_table` mapper (the origin report's correspondence matrices,
// docs/background.md §8):
// for every pixel of the image, the floor point it sees at one head pose and stance, or "none".
// Format (docs/mapping.md): a YAML text header ending with the line `end_header`, then the body,
// width × height cells, row-major from the top-left pixel, each two little-endian float32: the
// floor point's body-frame x and y in metres (z follows from the header's floor plane). A cell
// without a floor point has x = NaN and y = its reason code (CellReason).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/types.hpp"

namespace pawprint::lookup_table {

inline constexpr int kFormatVersion = 1;

/// Why a cell has no floor point (stored in y when x is NaN).
enum class CellReason : int { above_horizon = 0, not_sampled = 1 };

/// Everything the file says about how and where the table was made.
struct TableHeader {
  int width_px = 0;
  int height_px = 0;
  HeadAngles head;   ///< head angles the table was built at
  FloorPlane floor;  ///< floor plane in the body frame at build time
  double body_height_m = 0.0;
  double fx_px = 0.0, fy_px = 0.0, cx_px = 0.0, cy_px = 0.0;  ///< nominal camera (reference)
  std::string robot;                                          ///< robot description name
  std::string world;                                          ///< world it was built in
  std::string built_by;  ///< tool, method and sample count, free text
  int samples = 0;       ///< pixel → floor observations the table was filled from
};

/// The result of one lookup.
struct Lookup {
  MappingStatus status = MappingStatus::ok;
  float x_m = 0.0f;
  float y_m = 0.0f;
};

class LookupTable {
 public:
  LookupTable() = default;
  /// An all-"not sampled" table of the header's size.
  explicit LookupTable(TableHeader header);

  const TableHeader& header() const { return header_; }
  TableHeader& header() { return header_; }
  int width() const { return header_.width_px; }
  int height() const { return header_.height_px; }

  void set(int u, int v, float x_m, float y_m) {
    float* c = &cells_[2 * (static_cast<std::size_t>(v) * width() + u)];
    c[0] = x_m;
    c[1] = y_m;
  }
  void set_none(int u, int v, CellReason reason) {
    set(u, v, std::nanf(""), static_cast<float>(reason));
  }
  bool valid(int u, int v) const {
    return !std::isnan(cells_[2 * (static_cast<std::size_t>(v) * width() + u)]);
  }
  /// Cell (u, v): x, y (x NaN for none).
  const float* cell(int u, int v) const {
    return &cells_[2 * (static_cast<std::size_t>(v) * width() + u)];
  }
  int valid_cells() const;
  /// All cells, row-major, two floats (x, y) each: for batch kernels that read them directly.
  const float* cells() const { return cells_.data(); }

  /// The floor point seen at sub-pixel (u, v): bilinear interpolation between the four cells
  /// around it. If any of the four has no floor point there is none (the nearest cell's reason,
  /// or out_of_range at the rim of the valid region): no extrapolation. Pixels outside
  /// [-0.5, W-0.5] × [-0.5, H-0.5] are outside_image; between the outermost pixel centres and the
  /// image edge the edge cells are used. Always inlined: it is the whole per-pixel cost of the
  /// mapper (docs/background.md §10: ≤ 5 ns), and a call returning the struct through memory
  /// doubles it.
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  Lookup
  lookup(double u, double v) const {
    Lookup out;
    const int w = width(), h = height();
    if (!inside_image(u, v)) {
      out.status = MappingStatus::outside_image;
      return out;
    }
    const double uc = u < 0.0 ? 0.0 : (u > w - 1 ? w - 1 : u);
    const double vc = v < 0.0 ? 0.0 : (v > h - 1 ? h - 1 : v);
    int i = static_cast<int>(uc), j = static_cast<int>(vc);
    if (i > w - 2) i = w - 2;
    if (j > h - 2) j = h - 2;
    const float fu = static_cast<float>(uc - i), fv = static_cast<float>(vc - j);
    const float* a = &cells_[2 * (static_cast<std::size_t>(j) * w + i)];
    const float* b = a + 2 * w;
    // NaN propagates: any invalid corner makes the result NaN.
    const float x0 = a[0] + fu * (a[2] - a[0]), x1 = b[0] + fu * (b[2] - b[0]);
    const float y0 = a[1] + fu * (a[3] - a[1]), y1 = b[1] + fu * (b[3] - b[1]);
    out.x_m = x0 + fv * (x1 - x0);
    out.y_m = y0 + fv * (y1 - y0);
    if (std::isnan(out.x_m)) out.status = none_status(uc, vc);
    return out;
  }

  /// The cell of the pixel that contains (u, v), with no interpolation: the origin report's
  /// correspondence matrices exactly. Up to half a pixel coarser than lookup() and about half
  /// its cost. Statuses as lookup().
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  Lookup
  nearest(double u, double v) const {
    Lookup out;
    const int w = width(), h = height();
    if (!inside_image(u, v)) {
      out.status = MappingStatus::outside_image;
      return out;
    }
    // u + 0.5 ≥ 0 here, so truncation rounds down; the far edge belongs to the last cell.
    const int i = std::min(static_cast<int>(u + 0.5), w - 1);
    const int j = std::min(static_cast<int>(v + 0.5), h - 1);
    const float* c = cell(i, j);
    out.x_m = c[0];
    out.y_m = c[1];
    if (std::isnan(out.x_m)) out.status = none_status(i, j);
    return out;
  }

  /// (u, v) lies in [-0.5, W-0.5] × [-0.5, H-0.5], the image's pixels (NaN does not).
  bool inside_image(double u, double v) const {
    return u >= -0.5 && v >= -0.5 && u <= width() - 0.5 && v <= height() - 0.5;
  }

  /// Writes the file; throws std::runtime_error naming it if it cannot.
  void write(const std::filesystem::path& file) const;
  /// Reads a file; throws std::runtime_error naming the file and what is wrong.
  static LookupTable read(const std::filesystem::path& file);

 private:
  MappingStatus none_status(double u, double v) const;

  TableHeader header_;
  std::vector<float> cells_;  ///< 2 per cell
};

/// One observation: the pixel that sees a floor point (body frame, on the floor plane).
struct Sample {
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d floor_xy_m = Eigen::Vector2d::Zero();
};

struct FillOptions {
  double radius_px = 12.0;  ///< samples within this distance of a cell take part in its fit
  int min_samples = 8;      ///< fewer than this within the radius: the cell is not sampled
  double edge_px = 4.0;     ///< cells this close to the image's rim need no samples beyond it
};

/// Completes a table from scattered samples. The floor is a plane, so the pixel → floor map of a
/// pinhole camera is a homography; each cell gets the homography fitted (Gaussian-weighted least
/// squares, direct linear transform) to the samples around it, which is exact for a pinhole and
/// follows a mild lens distortion. A cell is filled only if samples surround it (one in each
/// quadrant within the radius): interpolation, never extrapolation, except by up to edge_px
/// towards the image's rim, where no sample can lie beyond. Cells that see the sky
/// (beyond the horizon of the homography fitted to all samples) are above_horizon, the other
/// unfilled ones not_sampled. Needs at least 4 samples; throws std::invalid_argument otherwise.
void fill_from_samples(LookupTable& table, const std::vector<Sample>& samples,
                       const FillOptions& options = {});

}  // namespace pawprint::lookup_table
