// SPDX-License-Identifier: Apache-2.0
// Offscreen rendering of a MuJoCo model on the CPU: an OSMesa context and MuJoCo's mjr renderer,
// reading back RGB8 images. No display, no GPU. The Simulator owns one (made on first use).
#pragma once

#include <memory>

#include "pawprint/core/image.hpp"

struct mjModel_;
struct mjData_;

namespace pawprint::sim {

/// Where a picture is taken from: a camera of the model (camera_id ≥ 0), or else a free camera
/// tracking body `track_body` from an azimuth, elevation (degrees) and distance.
struct View {
  int camera_id = -1;
  int track_body = -1;
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  double distance_m = 0.0;
};

class Renderer {
 public:
  /// Creates the context for the model's offscreen buffer (visual/global offwidth, offheight).
  /// Throws BackendError if OSMesa fails.
  Renderer(const mjModel_* model, bool shadows, bool sky);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Offscreen buffer size: the largest picture.
  int width() const;
  int height() const;

  /// The model in state `data` seen from `view`: RGB8, rows top to bottom. Throws BackendError
  /// for a view larger than the buffer or an all-zero image (no current GL context).
  Image render(mjData_* data, const View& view, int width_px, int height_px);

 private:
  struct Context;
  const mjModel_* model_;
  std::unique_ptr<Context> gl_;
};

}  // namespace pawprint::sim
