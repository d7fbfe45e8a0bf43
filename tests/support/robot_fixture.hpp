// SPDX-License-Identifier: Apache-2.0
// The shipped ERS-7 description (configs/robots/ers7.yaml), loaded once per test binary and shared
// by every test that needs a robot model.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint::test {

inline std::string ers7_path() {
  return std::string(PAWPRINT_SOURCE_DIR) + "/configs/robots/ers7.yaml";
}

/// The model; a description that does not load throws with every diagnostic.
inline std::shared_ptr<const RobotModel> ers7() {
  static const std::shared_ptr<const RobotModel> model = [] {
    Diagnostics d;
    auto m = load_robot_model(ers7_path(), d);
    if (!m) throw std::runtime_error("ers7.yaml does not load:\n" + d.to_string());
    return m;
  }();
  return model;
}

}  // namespace pawprint::test
