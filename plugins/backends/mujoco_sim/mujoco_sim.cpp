// SPDX-License-Identifier: Apache-2.0
#include "mujoco_sim.hpp"

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::sim {

ParamSchema MujocoSim::schema() {
  ParamSchema s;
  s.path("world", "", "world file (configs/worlds/*.yaml); unset: a plain grey floor, no marks");
  s.path("robot_description", "",
         "robot description used when the config has no robot: section; unset: "
         "configs/robots/ers7.yaml");
  s.number("timestep_ms", 2.0, "physics step").range(0.1, 10.0);
  s.number("kp_nm_per_rad", 10.0, "position-servo stiffness").range(0.01, 1000.0);
  s.number("damping_nms_per_rad", 0.1, "joint damping").range(0.0, 100.0);
  s.number("armature_kgm2", 0.002, "reflected servo inertia per joint").range(0.0, 1.0);
  s.number("max_torque_nm", 5.4542, "servo torque limit").range(0.01, 100.0);
  s.number("friction", 1.0, "paw-floor friction coefficient").range(0.0, 10.0);
  s.number("camera_rate_hz", 30.0, "head frames per second (0: no camera)").range(0.0, 120.0);
  s.choice("pixel_format", {"rgb8", "ycbcr_ers7"}, "rgb8",
           "head frame format (ycbcr_ers7: BT.601 full range, the ERS-7 band layout)");
  s.boolean("sky", true, "gradient sky above the horizon (else black)");
  s.boolean("shadows", false, "render shadows (costly on the CPU)");
  s.integer("msaa_samples", 0, "offscreen anti-aliasing samples (costly on the CPU)").range(0, 16);
  s.number("joint_noise_rad", 0.0, "Gaussian noise on measured joint angles").range(0.0, 0.1);
  s.integer("seed", 1, "seed of the noise generator").range(0, 1e15);
  s.number("fall_tilt_deg", 57.3, "trunk tilt beyond which the robot has fallen").range(1.0, 180.0);
  s.numbers("third_person_px", {0, 0},
            "largest third-person picture, width and height (0, 0: none beyond the head camera's "
            "size; pawprint run's contact sheet needs 320x240)")
      .size(2)
      .range(0, 4096);
  return s;
}

const char* MujocoSim::description() {
  return "MuJoCo simulation of the ERS-7 (model from the robot description, head camera "
         "rendered offscreen with OSMesa)";
}

void MujocoSim::on_configure(const ParamSet& p) {
  std::shared_ptr<const RobotModel> robot = context().robot;
  if (!robot) {
    // Until the loader hands every plugin the config's robot model, load it here.
    const std::filesystem::path file = p.has("robot_description")
                                           ? p.get_path("robot_description")
                                           : default_robot_description_path();
    Diagnostics d;
    robot = load_robot_model(file, d);
    if (!robot) throw ConfigError(d);
  }
  World world = default_world();
  if (p.has("world")) {
    const std::filesystem::path world_file = p.get_path("world");
    Diagnostics d;
    auto w = load_world(world_file, d);
    if (!w) throw ConfigError(d);
    world = *w;
  }
  SimOptions o;
  o.timestep_s = p.get_number("timestep_ms") / 1000.0;
  o.kp_nm_per_rad = p.get_number("kp_nm_per_rad");
  o.damping_nms_per_rad = p.get_number("damping_nms_per_rad");
  o.armature_kgm2 = p.get_number("armature_kgm2");
  o.max_torque_nm = p.get_number("max_torque_nm");
  o.friction = p.get_number("friction");
  o.camera_rate_hz = p.get_number("camera_rate_hz");
  o.frame_format =
      p.get_string("pixel_format") == "ycbcr_ers7" ? PixelFormat::ycbcr_ers7 : PixelFormat::rgb8;
  o.shadows = p.get_bool("shadows");
  o.sky = p.get_bool("sky");
  o.msaa_samples = static_cast<int>(p.get_int("msaa_samples"));
  o.joint_noise_rad = p.get_number("joint_noise_rad");
  o.seed = static_cast<std::uint64_t>(p.get_int("seed"));
  o.fall_tilt_rad = p.get_number("fall_tilt_deg") * 3.14159265358979323846 / 180.0;
  o.third_width_px = static_cast<int>(p.get_numbers("third_person_px")[0]);
  o.third_height_px = static_cast<int>(p.get_numbers("third_person_px")[1]);
  robot_ = robot;
  sim_ = std::make_unique<Simulator>(std::move(robot), std::move(world), o);
}

void MujocoSim::rebuild_world(World world) {
  const SimOptions options = sim_->options();
  sim_.reset();  // one OSMesa context at a time
  sim_ = std::make_unique<Simulator>(robot_, std::move(world), options);
}

SensorSnapshot MujocoSim::read() {
  SensorSnapshot s;
  s.time_s = sim_->time_s();
  s.joint_rad = sim_->measured_joints();
  s.paw_contact = sim_->paw_contacts();
  return s;
}

std::optional<CameraFrame> MujocoSim::grab_frame() { return sim_->take_frame(); }

WriteReport MujocoSim::write(const JointCommand& command) { return sim_->command(command); }

void MujocoSim::advance_to(double t_s) { sim_->advance_to(t_s); }

}  // namespace pawprint::sim

PAWPRINT_REGISTER_PLUGIN(pawprint::RobotBackend, pawprint::sim::MujocoSim, "mujoco_sim");
