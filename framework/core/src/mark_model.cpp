// SPDX-License-Identifier: Apache-2.0
#include "pawprint/core/mark_model.hpp"

#include <cmath>

namespace pawprint {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double MarkModel::size_of_area(double area) const {
  if (area <= 0.0) return 0.0;
  return shape == MarkShape::disc ? 2.0 * std::sqrt(area / kPi) : std::sqrt(area);
}

double MarkModel::circumradius_m() const {
  return shape == MarkShape::disc ? size_m / 2.0 : size_m * std::sqrt(0.5);
}

std::optional<double> MarkModel::hue_deg() const {
  for (const auto& [name, hue] : mark_color_classes())
    if (name == color) return hue;
  return std::nullopt;
}

const std::vector<std::pair<std::string, double>>& mark_color_classes() {
  static const std::vector<std::pair<std::string, double>> classes{
      {"red", 0.0},    {"orange", 30.0}, {"yellow", 60.0},  {"green", 120.0},
      {"cyan", 180.0}, {"blue", 240.0},  {"magenta", 300.0}};
  return classes;
}

}  // namespace pawprint
