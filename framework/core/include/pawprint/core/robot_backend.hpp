// SPDX-License-Identifier: Apache-2.0
// Backend stage: the robot (simulated or real). The scheduler calls, once per tick and in this
// order: read() → grab_frame() → write() → advance_to().
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "pawprint/core/image.hpp"
#include "pawprint/core/joint_command.hpp"
#include "pawprint/core/plugin.hpp"

namespace pawprint {

struct SensorSnapshot {
  double time_s = 0.0;                ///< backend time of the reading
  JointVector joint_rad{};            ///< measured joint angles
  std::array<bool, 4> paw_contact{};  ///< per Leg: the paw switch / contact is pressed
};

/// What happened to a written command.
struct WriteReport {
  std::vector<JointId> clamped;  ///< joints whose target was outside the limits and was clamped
};

class RobotBackend : public Plugin {
 public:
  static constexpr const char* kStage = "backend";
  /// The latest joint angles and switches.
  virtual SensorSnapshot read() = 0;
  /// A new camera frame if one was captured since the last call, else nullopt.
  virtual std::optional<CameraFrame> grab_frame() = 0;
  /// Sends joint targets. A backend never sends a target outside the joint limits: it clamps and
  /// reports the clamp. May throw BackendError if the robot is gone.
  virtual WriteReport write(const JointCommand& command) = 0;
  /// Lets the robot run until scheduler time `t_s`: a simulator steps its physics to it; a real
  /// robot does nothing (time passes by itself).
  virtual void advance_to(double t_s) { (void)t_s; }
};

}  // namespace pawprint
