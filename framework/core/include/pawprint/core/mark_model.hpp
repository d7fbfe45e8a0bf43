// SPDX-License-Identifier: Apache-2.0
// The physical mark a behaviour looks for, from the config's `mark:` section: its shape, its
// size on the floor and its colour class, with tolerances. One home for what "the mark" is: the
// floor check (pawprint/runtime/floor_check.hpp) holds every detection to it, skills read it
// through StageAccess::mark_model(). SI units (metres).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pawprint {

enum class MarkShape {
  square,  ///< a square of side size_m, at any yaw
  disc,    ///< a disc of diameter size_m
  any,     ///< any compact flat shape with the area of a size_m square
};

struct MarkModel {
  MarkShape shape = MarkShape::square;
  double size_m = 0.04;
  /// A detection seen whole is the mark if its size on the floor is within size_m × (1 ± this).
  double size_tolerance = 0.25;
  /// ... and if its floor outline is no more elongated than this (sqrt of the ratio of its
  /// principal second moments; 1 for a square or a disc) times 1 + one pixel's floor length over
  /// size_m. A 3-D object's outline mapped to the floor is stretched away from the camera.
  double max_elongation = 1.15;
  /// The corner ratio (farthest outline point from the centroid over sqrt(area)) that divides a
  /// square (0.707) from a disc (0.564), for shape square and disc.
  double square_disc_corner_ratio = 0.635;
  /// The colour class (`color:`): a name of mark_color_classes(), or `any` (no colour test).
  std::string color = "red";
  /// A detection is of the mark's colour if the median hue of its coloured pixels lies within
  /// this of hue_deg() (pawprint/vision/region_hue.hpp)...
  double hue_tolerance_deg = 10.0;
  /// ... counting the pixels of at least this HSV saturation ((max - min) / max of R, G, B): a
  /// grey floor, glare and the robot's white shell have almost none.
  double min_saturation = 0.25;

  /// The model shape's size of a floor area: a square's side, a disc's diameter.
  double size_of_area(double area_m2) const;
  /// The radius of the smallest disc holding the mark at any yaw (a square's half diagonal).
  double circumradius_m() const;
  /// The colour class's hue in degrees (HSV hue: 0 red, 120 green, 240 blue); none for `any` (or
  /// a name that is not a class).
  std::optional<double> hue_deg() const;
};

/// The colour classes a mark model names, with their hues in degrees: red 0, orange 30,
/// yellow 60, green 120, cyan 180, blue 240, magenta 300.
const std::vector<std::pair<std::string, double>>& mark_color_classes();

}  // namespace pawprint
