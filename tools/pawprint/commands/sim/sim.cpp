// SPDX-License-Identifier: Apache-2.0
// `pawprint sim snapshot WORLD [--pose stand] [--out x.png]`: builds the simulated ERS-7 in a
// world, lets it settle in the pose, and writes the head view and a third-person view side by
// side. Exit 2 for a bad world, robot description or pose.
#include <iostream>

#include "command.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/sim/simulator.hpp"
#include "pawprint/sim/snapshot.hpp"

namespace {

struct Options {
  std::string world;
  std::string pose = "stand";
  std::string out = "snapshot.png";
  std::string robot;
  double settle_s = 1.0;
  std::vector<double> head_deg;
  int width = 640;
  int height = 480;
};

void snapshot(const Options& o) {
  pawprint::Diagnostics d;
  const auto robot = pawprint::load_robot_model(
      o.robot.empty() ? pawprint::default_robot_description_path() : std::filesystem::path(o.robot),
      d);
  auto world = pawprint::sim::load_world(o.world, d);
  if (!robot || !world) throw pawprint::cli::CommandExit{2, d.to_string()};
  // "stand" is the description's default standing posture; anything else names a posture.
  if (o.pose != "stand") {
    try {
      (void)robot->posture(o.pose);
    } catch (const std::out_of_range& e) {
      throw pawprint::cli::CommandExit{2, e.what()};
    }
    world->robot.posture = o.pose;
  }
  pawprint::sim::SimOptions options;
  options.camera_rate_hz = 0.0;
  options.third_width_px = o.width;
  options.third_height_px = o.height;
  pawprint::sim::Simulator sim(robot, *world, options);
  if (!o.head_deg.empty()) {
    if (o.head_deg.size() != 3)
      throw pawprint::cli::CommandExit{2, "--head-deg needs TILT,PAN,NOD"};
    pawprint::JointCommand c;
    const pawprint::JointId head[3] = {pawprint::JointId::head_tilt, pawprint::JointId::head_pan,
                                       pawprint::JointId::head_nod};
    for (int i = 0; i < 3; ++i)
      c.target_rad[pawprint::index_of(head[i])] = o.head_deg[i] * 3.14159265358979323846 / 180.0;
    for (pawprint::JointId j : sim.command(c).clamped)
      std::cerr << "clamped " << pawprint::joint_name(j) << " to its limits\n";
  }
  sim.advance_to(o.settle_s);
  pawprint::sim::write_png(o.out, pawprint::sim::side_by_side(sim, o.width, o.height));
  const auto body = sim.body_pose();
  std::cout << o.out << ": head view | third-person view after " << o.settle_s << " s; body at "
            << body.position_m.transpose() << (sim.fallen() ? " (fallen)" : "") << "\n";
}

void setup(CLI::App& app) {
  CLI::App* sim = app.add_subcommand("sim", "MuJoCo simulator tools");
  sim->require_subcommand(1);
  auto o = std::make_shared<Options>();
  CLI::App* snap = sim->add_subcommand("snapshot", "Render the head view and a third-person view");
  snap->add_option("world", o->world, "World file (configs/worlds/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  snap->add_option("--pose", o->pose, "Posture: stand or a posture of the robot description");
  snap->add_option("--out", o->out, "PNG file to write");
  snap->add_option("--robot", o->robot, "Robot description (default configs/robots/ers7.yaml)");
  snap->add_option("--head-deg", o->head_deg, "Head tilt,pan,nod in degrees (default: the pose's)")
      ->delimiter(',');
  snap->add_option("--settle-s", o->settle_s, "Simulated seconds before the picture");
  snap->add_option("--width", o->width, "Third-person view width (px)");
  snap->add_option("--height", o->height, "Third-person view height (px)");
  snap->callback([o] {
    try {
      snapshot(*o);
    } catch (const pawprint::BackendError& e) {
      throw pawprint::cli::CommandExit{1, e.what()};
    }
  });
}

}  // namespace

PAWPRINT_CLI_COMMAND(sim, setup);
