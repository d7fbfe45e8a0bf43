// SPDX-License-Identifier: Apache-2.0
// The MuJoCo simulation of the ERS-7 in a World: the model is generated as MJCF text from the
// robot description (mjcf.hpp), so every geometric number comes from configs/robots/*.yaml.
// Physics steps at a fixed period; the head camera renders offscreen on the CPU through OSMesa
// (renderer.hpp).
//
// This class is also the supervisor (the origin report's Webots supervisor,
// docs/background.md §8): ground truth, placing and
// moving marks, teleporting the robot, reset. The mujoco_sim backend plugin wraps it.
//
// World frame: origin on the floor, z up. The robot's body frame is the trunk body's frame.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/image.hpp"
#include "pawprint/core/joint_command.hpp"
#include "pawprint/core/robot_backend.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/sim/options.hpp"
#include "pawprint/sim/world.hpp"

struct mjModel_;
struct mjData_;

namespace pawprint {
class RobotModel;
}

namespace pawprint::sim {

class Renderer;

/// Rigid pose in the world.
struct Pose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns: body x, y, z in world
};

struct PawTruth {
  bool in_contact = false;
  Eigen::Vector3d contact_m = Eigen::Vector3d::Zero();      ///< world; valid when in_contact
  Eigen::Vector3d ball_centre_m = Eigen::Vector3d::Zero();  ///< world
};

struct MarkTruth {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< centre on the floor (world)
  double yaw_rad = 0.0;
  double top_z_m = 0.0;  ///< height of the mark's upper face
};

class Simulator {
 public:
  /// Builds and compiles the model. Throws BackendError with MuJoCo's message on failure.
  Simulator(std::shared_ptr<const RobotModel> robot, World world, SimOptions options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// The generated MJCF (for docs and debugging).
  const std::string& mjcf() const { return mjcf_; }
  const RobotModel& robot() const { return *robot_; }
  const World& world() const { return world_; }
  const SimOptions& options() const { return options_; }

  // --- Time --------------------------------------------------------------------------------
  /// Back to the world's start: robot standing in its posture on the floor, marks at their
  /// places, time 0, the noise generator reseeded with `seed`.
  void reset(std::uint64_t seed);
  void reset() { reset(options_.seed); }
  double time_s() const;
  /// One physics step (servo setpoints move at most max speed · dt towards the targets).
  void step();
  /// Steps until time_s() ≥ t_s − dt/2; captures head frames on the way.
  void advance_to(double t_s);

  // --- Robot I/O (what the backend plugin exposes) ------------------------------------------
  /// Clamps every given target into its limits (NaN → the limit-clamped 0) and stores it.
  WriteReport command(const JointCommand& command);
  /// Current targets (after clamping).
  const JointVector& targets() const { return target_; }
  /// The clamp report since the last reset(): per joint, how many commanded targets were outside
  /// its limits (or NaN) and were clamped. All zero: no command ever left the limits.
  const std::array<std::uint64_t, kJointCount>& clamp_counts() const { return clamp_counts_; }
  /// Measured joint angles (plus the configured noise). Tail and mouth are not simulated:
  /// they report their speed-limited setpoints.
  JointVector measured_joints();
  /// Per Leg: the paw ball touches the floor.
  std::array<bool, 4> paw_contacts() const;
  /// The newest head frame captured since the last call, if any.
  std::optional<CameraFrame> take_frame();

  // --- Rendering ---------------------------------------------------------------------------
  /// The head camera's view now (RGB8, rows top to bottom, the description's resolution).
  Image render_head();
  /// A third-person view tracking the trunk. Width/height at most the option's third-person size.
  /// Azimuth 0 looks along world +x (from behind a robot with yaw 0).
  Image render_third_person(int width_px, int height_px, double azimuth_deg = 65.0,
                            double elevation_deg = -30.0, double distance_m = 0.9);

  // --- Supervisor --------------------------------------------------------------------------
  Pose body_pose() const;
  /// Trunk tilt: angle between the body z axis and the world vertical.
  double trunk_tilt_rad() const;
  /// Tilt above the threshold, or the trunk or head touching the floor.
  bool fallen() const;
  std::array<PawTruth, 4> paw_truth() const;
  std::vector<std::string> mark_names() const;
  MarkTruth mark(const std::string& name) const;  ///< throws std::out_of_range
  /// Places a mark (also stops it following its path until reset()).
  void place_mark(const std::string& name, const Eigen::Vector2d& position_m, double yaw_rad);
  /// Teleports the robot: trunk pose, joint angles (also the targets), zero velocities.
  void set_state(const Pose& body, const JointVector& joints);
  /// Where the robot starts: its stance on the floor for `joints` from the kinematics.
  Pose standing_pose(const JointVector& joints) const;
  /// Ball centre of a paw and the head camera, in the body frame, from the simulated bodies.
  Eigen::Vector3d ball_centre_in_body(Leg leg) const;
  CameraPose camera_in_body() const;

  const mjModel_* mj_model() const { return m_; }
  mjData_* mj_data() { return d_; }

 private:
  void update_marks();
  Image render(int camera_id, int width, int height, double azimuth, double elevation,
               double distance);

  std::shared_ptr<const RobotModel> robot_;
  World world_;
  SimOptions options_;
  std::string mjcf_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::unique_ptr<Renderer> renderer_;

  std::array<int, kJointCount> qpos_adr_{};  ///< -1 for joints not in the model
  std::array<int, kJointCount> dof_adr_{};
  std::array<int, kJointCount> actuator_{};
  std::array<int, 4> paw_geom_{};
  std::vector<int> body_geoms_;  ///< trunk and head collision geoms (for fallen())
  int floor_geom_ = -1;
  int trunk_body_ = -1;
  int head_camera_ = -1;
  std::vector<int> mark_mocap_;             ///< per world_.marks
  std::vector<bool> mark_follows_;          ///< false after place_mark()
  std::vector<Eigen::Vector3d> mark_pose_;  ///< x, y, yaw per mark

  std::array<std::uint64_t, kJointCount> clamp_counts_{};
  JointVector target_{};    ///< clamped targets
  JointVector setpoint_{};  ///< speed-limited servo setpoints
  JointVector max_speed_{};
  std::mt19937_64 rng_;
  double next_capture_s_ = 0.0;
  std::uint64_t frame_sequence_ = 0;
  std::optional<CameraFrame> pending_frame_;
};

/// MuJoCo's fatal errors normally print and exit(); this installs handlers that throw
/// BackendError instead (and route warnings to stderr rather than MUJOCO_LOG.TXT). Idempotent.
void install_mujoco_error_handlers();

}  // namespace pawprint::sim
