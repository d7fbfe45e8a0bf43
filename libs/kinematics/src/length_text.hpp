// SPDX-License-Identifier: Apache-2.0
// Lengths in messages of the kinematics library ("12.3 mm"). Internal to libs/kinematics.
#pragma once

#include <cstdio>
#include <string>

namespace pawprint {

inline std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1e3);
  return buf;
}

}  // namespace pawprint
