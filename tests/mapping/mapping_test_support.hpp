// SPDX-License-Identifier: Apache-2.0
// Shared by the mapping tests: the ERS-7 description, configured mappers, and the pinhole
// projection written out independently of the mappers.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "robot_fixture.hpp"

namespace pawprint::test {

inline std::shared_ptr<const RobotModel> robot() { return ers7(); }

/// A mapper `name` configured with `params_yaml` (a YAML map) and the ERS-7 description (none
/// with with_robot false).
inline std::unique_ptr<FloorMapper> make_mapper(const std::string& name,
                                                const std::string& params_yaml = "{}",
                                                bool with_robot = true) {
  auto mapper = Registry::instance().create<FloorMapper>(name);
  const PluginInfo* info = Registry::instance().find("mapping", name);
  Diagnostics d;
  auto root = load_yaml_text("params: " + params_yaml + "\n", "test.yaml", d);
  ParamSet p = validate_params((*root)["params"], info->schema(), name);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  PluginContext context;
  if (with_robot) context.robot = robot();
  mapper->configure(p, context);
  return mapper;
}

/// The pinhole projection of a body-frame point, or nullopt if it is behind the camera or
/// outside the image.
inline std::optional<Eigen::Vector2d> project(const ViewGeometry& view, const PinholeIntrinsics& k,
                                              const Eigen::Vector3d& point) {
  const Eigen::Vector3d p = view.camera.axes.transpose() * (point - view.camera.position_m);
  if (p.z() <= 1e-6) return std::nullopt;
  const Eigen::Vector2d px(k.cx_px + k.fx_px * p.x() / p.z(), k.cy_px + k.fy_px * p.y() / p.z());
  if (px.x() < -0.5 || px.y() < -0.5 || px.x() > k.width_px - 0.5 || px.y() > k.height_px - 0.5) {
    return std::nullopt;
  }
  return px;
}

}  // namespace pawprint::test
