// SPDX-License-Identifier: Apache-2.0
// The simulator's options (the mujoco_sim backend's parameters): physics, servos, rendering,
// noise. Read by the MJCF builder (mjcf.hpp) and the Simulator (simulator.hpp).
#pragma once

#include <cstdint>

#include "pawprint/core/image.hpp"

namespace pawprint::sim {

struct SimOptions {
  double timestep_s = 0.002;         ///< physics step
  double kp_nm_per_rad = 10.0;       ///< position-servo stiffness
  double damping_nms_per_rad = 0.1;  ///< joint damping (MuJoCo 2.2.2 has no actuator kv)
  double armature_kgm2 = 0.002;      ///< reflected gearbox inertia; keeps the small links stable
  double max_torque_nm = 5.4542;     ///< servo torque limit (Webots ERS-7 maxTorque)
  double friction = 1.0;             ///< paw–floor sliding friction coefficient
  double inertia_radius_m = 0.01;    ///< each point mass is a solid sphere of this radius
  double camera_rate_hz = 30.0;      ///< head frames per second (0: no head camera)
  /// Format of the head frames: rgb8, or the ERS-7 layout ycbcr_ers7, converted from the rendered
  /// RGB with pawprint_vision's colour model (BT.601 full range).
  PixelFormat frame_format = PixelFormat::rgb8;
  bool shadows = false;  ///< shadow maps: the largest rendering cost on the CPU
  bool sky = true;       ///< a gradient above the horizon (else black)
  int msaa_samples = 0;  ///< offscreen multisampling (0 = off)
  /// Largest third-person view. It fixes the offscreen buffer (2.2.2 cannot resize it); 0 keeps
  /// the buffer at the head camera's size, which is cheapest to clear every frame.
  int third_width_px = 0;
  int third_height_px = 0;
  double joint_noise_rad = 0.0;  ///< Gaussian noise on the measured joint angles
  std::uint64_t seed = 1;        ///< seeds the noise; same seed, same run
  double fall_tilt_rad = 1.0;    ///< trunk tilt beyond which the robot counts as fallen
};

}  // namespace pawprint::sim
