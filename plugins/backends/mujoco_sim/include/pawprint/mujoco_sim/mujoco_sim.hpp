// SPDX-License-Identifier: Apache-2.0
// The mujoco_sim backend plugin: the ERS-7 simulated in MuJoCo (the sim library,
// pawprint/sim/simulator.hpp; README.md). It implements SimulatedBackend, through which the
// library reaches the simulator behind a pipeline (simulator_of) without knowing this class.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "pawprint/core/robot_backend.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/sim/simulated_backend.hpp"
#include "pawprint/sim/simulator.hpp"

namespace pawprint::mujoco_sim {

/// The plugin's parameters: most are SimOptions fields (their defaults are SimOptions'); the
/// others are in config units, turned into SimOptions by on_configure.
struct MujocoSimSettings {
  std::optional<std::filesystem::path> world;
  std::optional<std::filesystem::path> robot_description;
  double timestep_ms = 2.0;
  sim::SimOptions
      sim;  ///< timestep_s, fall_tilt_rad and the third-person size come from the keys below
  double fall_tilt_deg = 57.3;
  std::vector<double> third_person_px{0, 0};
};

class MujocoSim final : public RobotBackend, public sim::SimulatedBackend {
 public:
  static SettingsSchema<MujocoSimSettings> settings_schema();
  static ParamSchema schema();
  static const char* description();

  SensorSnapshot read() override;
  std::optional<CameraFrame> grab_frame() override;
  WriteReport write(const JointCommand& command) override;
  void advance_to(double t_s) override;

  /// The supervisor: ground truth, marks, reset. Valid after configure().
  sim::Simulator& simulator() override { return *sim_; }
  /// Replaces the simulator by one built in `world` (same robot, same options; time 0). For
  /// evaluation's world variants (episode.hpp); call it before the pipeline is activated, since
  /// it invalidates any Simulator reference taken before.
  void rebuild_world(sim::World world) override;

 protected:
  void on_configure(const ParamSet& params) override;

 private:
  std::shared_ptr<const RobotModel> robot_;
  std::unique_ptr<sim::Simulator> sim_;
};

}  // namespace pawprint::mujoco_sim
