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

}  // namespace pawprint
