// SPDX-License-Identifier: Apache-2.0
#include "pawprint/mujoco_sim/mujoco_sim.hpp"

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::mujoco_sim {

SettingsSchema<MujocoSimSettings> MujocoSim::settings_schema() {
  using S = MujocoSimSettings;
  SettingsSchema<S> s;
  s.path("world", &S::world,
         "world file (configs/worlds/*.yaml); unset: a plain grey floor, no marks");
  s.path("robot_description", &S::robot_description,
         "robot description used when the config has no robot: section; unset: "
         "configs/robots/ers7.yaml");
  s.number("timestep_ms", &S::timestep_ms, "physics step").range(0.1, 10.0);
  s.nested(&S::sim, [](SettingsSchema<sim::SimOptions>& o) {
    using O = sim::SimOptions;
    o.number("kp_nm_per_rad", &O::kp_nm_per_rad, "position-servo stiffness").range(0.01, 1000.0);
    o.number("damping_nms_per_rad", &O::damping_nms_per_rad, "joint damping").range(0.0, 100.0);
    o.number("armature_kgm2", &O::armature_kgm2, "reflected servo inertia per joint")
        .range(0.0, 1.0);
    o.number("max_torque_nm", &O::max_torque_nm, "servo torque limit").range(0.01, 100.0);
    o.number("friction", &O::friction, "paw-floor friction coefficient").range(0.0, 10.0);
    o.number("camera_rate_hz", &O::camera_rate_hz, "head frames per second (0: no camera)")
        .range(0.0, 120.0);
    o.choice("pixel_format", &O::frame_format,
             {{"rgb8", PixelFormat::rgb8}, {"ycbcr_ers7", PixelFormat::ycbcr_ers7}},
             "head frame format (ycbcr_ers7: BT.601 full range, the ERS-7 band layout)");
    o.boolean("sky", &O::sky, "gradient sky above the horizon (else black)");
    o.boolean("shadows", &O::shadows, "render shadows (costly on the CPU)");
    o.integer("msaa_samples", &O::msaa_samples,
              "offscreen anti-aliasing samples (costly on the CPU)")
        .range(0, 16);
    o.number("joint_noise_rad", &O::joint_noise_rad, "Gaussian noise on measured joint angles")
        .range(0.0, 0.1);
    o.integer("seed", &O::seed, "seed of the noise generator").range(0, 1e15);
  });
  s.number("fall_tilt_deg", &S::fall_tilt_deg, "trunk tilt beyond which the robot has fallen")
      .range(1.0, 180.0);
  s.numbers("third_person_px", &S::third_person_px,
            "largest third-person picture, width and height (0, 0: none beyond the head camera's "
            "size; pawprint run's contact sheet needs 320x240)")
      .size(2)
      .range(0, 4096);
  return s;
}

ParamSchema MujocoSim::schema() { return settings_schema().schema(); }

const char* MujocoSim::description() {
  return "MuJoCo simulation of the ERS-7 (model from the robot description, head camera "
         "rendered offscreen with OSMesa)";
}

void MujocoSim::on_configure(const ParamSet& p) {
  const MujocoSimSettings s = settings_schema().fill(p);
  std::shared_ptr<const RobotModel> robot = context().robot;
  if (!robot) {
    // Until the loader hands every plugin the config's robot model, load it here.
    const std::filesystem::path file =
        s.robot_description ? *s.robot_description : default_robot_description_path();
    Diagnostics d;
    robot = load_robot_model(file, d);
    if (!robot) throw ConfigError(d);
  }
  sim::World world = sim::default_world();
  if (s.world) {
    Diagnostics d;
    auto w = sim::load_world(*s.world, d);
    if (!w) throw ConfigError(d);
    world = *w;
  }
  sim::SimOptions o = s.sim;
  o.timestep_s = s.timestep_ms / 1000.0;
  o.fall_tilt_rad = s.fall_tilt_deg * 3.14159265358979323846 / 180.0;
  o.third_width_px = static_cast<int>(s.third_person_px[0]);
  o.third_height_px = static_cast<int>(s.third_person_px[1]);
  robot_ = robot;
  sim_ = std::make_unique<sim::Simulator>(std::move(robot), std::move(world), o);
}

void MujocoSim::rebuild_world(sim::World world) {
  const sim::SimOptions options = sim_->options();
  sim_.reset();  // one OSMesa context at a time
  sim_ = std::make_unique<sim::Simulator>(robot_, std::move(world), options);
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

}  // namespace pawprint::mujoco_sim

PAWPRINT_REGISTER_PLUGIN(pawprint::RobotBackend, pawprint::mujoco_sim::MujocoSim, "mujoco_sim");
