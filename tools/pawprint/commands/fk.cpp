// SPDX-License-Identifier: Apache-2.0
// `pawprint fk --leg LF J1 J2 J3 [--robot FILE] [--json]`: leg forward kinematics. Prints the
// knee point, the ball centre and the contact point (ball centre − radius · body z) in metres,
// body frame. Exit 0; angles outside the joint limits are computed anyway, with a warning.
#include <iostream>

#include "command.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace {

using namespace pawprint;

struct Options {
  std::string robot;
  std::string leg = "LF";
  std::vector<double> joints;
  bool json = false;
};

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void run(const Options& o) {
  const auto model = load_robot_model_or_throw(o.robot);
  const Leg leg = *leg_from_name(o.leg);
  const LegAngles q(o.joints[0], o.joints[1], o.joints[2]);
  const LegPoints p = model->leg_points(leg, q);
  bool inside = true;
  for (int k = 0; k < 3; ++k) inside = inside && model->leg(leg).joints[k].limits.contains(q[k]);
  if (o.json) {
    cli::print_json({{"leg", o.leg},
                     {"joints_rad", {q[0], q[1], q[2]}},
                     {"within_limits", inside},
                     {"knee_m", vec(p.knee_m)},
                     {"ball_centre_m", vec(p.ball_centre_m)},
                     {"contact_m", vec(p.contact_m)},
                     {"robot", o.robot}});
    return;
  }
  if (!inside) std::cerr << "warning: the angles are outside " << o.leg << "'s joint limits\n";
  auto line = [](const char* name, const Eigen::Vector3d& v) {
    std::printf("%-12s %10.6f %10.6f %10.6f  m\n", name, v.x(), v.y(), v.z());
  };
  std::printf("%s at (%.6f, %.6f, %.6f) rad, body frame (x forward, y left, z up)\n", o.leg.c_str(),
              q[0], q[1], q[2]);
  line("knee", p.knee_m);
  line("ball centre", p.ball_centre_m);
  line("contact", p.contact_m);
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->robot = default_robot_description_path(PAWPRINT_SOURCE_DIR).string();
  CLI::App* cmd = app.add_subcommand("fk",
                                     "Leg forward kinematics: joint angles (rad) → knee, "
                                     "ball centre and contact point (m, body frame)");
  cmd->add_option("--leg", o->leg, "LF, RF, LH or RH")
      ->check(CLI::IsMember({"LF", "RF", "LH", "RH"}))
      ->capture_default_str();
  cmd->add_option("joints", o->joints, "J1 J2 J3 in radians")->required()->expected(3);
  cmd->add_option("--robot", o->robot, "robot description")->capture_default_str();
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(fk, setup);
