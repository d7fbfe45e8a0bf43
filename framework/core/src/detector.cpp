// SPDX-License-Identifier: Apache-2.0
#include "pawprint/core/detector.hpp"

#include <cstddef>

namespace pawprint {

std::vector<Eigen::Vector2d> outline_of_row_runs(int v_first, const std::vector<int>& first,
                                                 const std::vector<int>& last) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t n = first.size();
  if (n == 0 || last.size() != n) return out;
  // Down the left ends: a vertex at the top and the bottom of a row whose left end differs from
  // the row above (below); a left end that stays put is one vertical edge.
  for (std::size_t i = 0; i < n; ++i) {
    const double u = first[i] - 0.5;
    const double v = v_first + static_cast<double>(i);
    if (i == 0 || first[i] != first[i - 1]) out.emplace_back(u, v - 0.5);
    if (i + 1 == n || first[i] != first[i + 1]) out.emplace_back(u, v + 0.5);
  }
  // Up the right ends.
  for (std::size_t k = n; k-- > 0;) {
    const double u = last[k] + 0.5;
    const double v = v_first + static_cast<double>(k);
    if (k + 1 == n || last[k] != last[k + 1]) out.emplace_back(u, v + 0.5);
    if (k == 0 || last[k] != last[k - 1]) out.emplace_back(u, v - 0.5);
  }
  return out;
}

}  // namespace pawprint
