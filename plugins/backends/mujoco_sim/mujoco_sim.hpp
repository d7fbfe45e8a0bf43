// SPDX-License-Identifier: Apache-2.0
// The mujoco_sim backend plugin: the ERS-7 simulated in MuJoCo (the sim library,
// pawprint/sim/simulator.hpp; README.md). It implements SimulatedBackend, through which the
// library reaches the simulator behind a pipeline (simulator_of) without knowing this class.
#pragma once

#include <memory>

#include "pawprint/core/robot_backend.hpp"
#include "pawprint/sim/simulated_backend.hpp"

namespace pawprint::sim {

class MujocoSim final : public RobotBackend, public SimulatedBackend {
 public:
  static ParamSchema schema();
  static const char* description();

  SensorSnapshot read() override;
  std::optional<CameraFrame> grab_frame() override;
  WriteReport write(const JointCommand& command) override;
  void advance_to(double t_s) override;

  /// The supervisor: ground truth, marks, reset. Valid after configure().
  Simulator& simulator() override { return *sim_; }
  /// Replaces the simulator by one built in `world` (same robot, same options; time 0). For
  /// evaluation's world variants (episode.hpp); call it before the pipeline is activated, since
  /// it invalidates any Simulator reference taken before.
  void rebuild_world(World world) override;

 protected:
  void on_configure(const ParamSet& params) override;

 private:
  std::shared_ptr<const RobotModel> robot_;
  std::unique_ptr<Simulator> sim_;
};

}  // namespace pawprint::sim
