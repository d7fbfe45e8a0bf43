// SPDX-License-Identifier: Apache-2.0
// `pawprint ik --leg LF X Y Z [--point ball|contact] [--seed J1 J2 J3] [--robot FILE] [--json]`:
// the exact leg IK. Prints the status (ok, out_of_reach, joint_limit), the joint angles (rad)
// and the residual (m). The seed picks the branch; by default the robot's standing posture.
// Exit 0 if ok, 1 otherwise.
#include <iostream>

#include "command.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace {

using namespace pawprint;

struct Options {
  std::string robot;
  std::string leg = "LF";
  std::string point = "ball";
  std::vector<double> target;
  std::vector<double> seed;
  bool json = false;
};

void run(const Options& o) {
  const auto model = load_robot_model_or_throw(o.robot);
  const Leg leg = *leg_from_name(o.leg);
  const FootPoint point = o.point == "contact" ? FootPoint::contact : FootPoint::ball_centre;
  const Eigen::Vector3d target(o.target[0], o.target[1], o.target[2]);
  const LegAngles seed = o.seed.empty() ? leg_angles(model->default_posture(), leg)
                                        : LegAngles(o.seed[0], o.seed[1], o.seed[2]);
  const IkResult r = model->solve_leg(leg, target, point, seed);
  const LegAngles& q = r.angles_rad;
  if (o.json) {
    cli::print_json({{"leg", o.leg},
                     {"point", o.point == "contact" ? "contact" : "ball_centre"},
                     {"target_m", {target.x(), target.y(), target.z()}},
                     {"seed_rad", {seed[0], seed[1], seed[2]}},
                     {"status", std::string(ik_status_name(r.status))},
                     {"joints_rad", {q[0], q[1], q[2]}},
                     {"residual_m", r.residual_m},
                     {"robot", o.robot}});
  } else {
    std::printf("%s %s: %s\n", o.leg.c_str(), o.point.c_str(),
                std::string(ik_status_name(r.status)).c_str());
    if (r.ok()) {
      std::printf("joints   %10.6f %10.6f %10.6f  rad\nresidual %10.3g  m\n", q[0], q[1], q[2],
                  r.residual_m);
    } else {
      std::printf("misses by %.6f m (no command: the seed, clamped, is %.6f %.6f %.6f rad)\n",
                  r.residual_m, q[0], q[1], q[2]);
    }
  }
  if (!r.ok()) throw cli::CommandExit{1, ""};
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->robot = default_robot_description_path(PAWPRINT_SOURCE_DIR).string();
  CLI::App* cmd = app.add_subcommand(
      "ik", "Exact leg IK: a foot target (m, body frame) → joint angles (rad); exit 1 if not ok");
  cmd->add_option("--leg", o->leg, "LF, RF, LH or RH")
      ->check(CLI::IsMember({"LF", "RF", "LH", "RH"}))
      ->capture_default_str();
  cmd->add_option("target", o->target, "X Y Z in metres")->required()->expected(3);
  cmd->add_option("--point", o->point, "which foot point the target is: ball (centre) or contact")
      ->check(CLI::IsMember({"ball", "contact"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "current J1 J2 J3 (rad) for the branch choice")->expected(3);
  cmd->add_option("--robot", o->robot, "robot description")->capture_default_str();
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(ik, setup);
