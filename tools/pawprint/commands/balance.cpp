// SPDX-License-Identifier: Apache-2.0
// `pawprint balance --lift LF [--margin-m 0.015] [--posture NAME] [--max-lower-m 0.04]
//                   [--choose-paw X Y Z] [--robot FILE] [--json]`
// From a posture of the robot description (default: its standing posture): the centre of mass,
// its margin in the triangle of the three other feet before and after the body shift that makes
// lifting the paw safe, the shift, and the shifted feet and joint angles. With --choose-paw, also
// which front paw should reach that floor point (m, body frame) and why. Exit 0 if the shift
// (and, with --choose-paw, a paw) was found, 1 otherwise.
#include <iostream>

#include "command.hpp"
#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/paw_choice.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace {

using namespace pawprint;

struct Options {
  std::string robot;
  std::string lift = "LF";
  std::string posture;
  double margin_m = 0.015;
  double max_lower_m = 0.04;
  std::vector<double> choose;
  bool json = false;
};

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void run(const Options& o) {
  const auto model = load_robot_model_or_throw(o.robot);
  const std::string posture = o.posture.empty() ? model->description().default_posture : o.posture;
  const JointVector& joints = model->posture(posture);
  const Leg lift = *leg_from_name(o.lift);
  const LiftShift s = shift_for_lift(*model, joints, lift, o.margin_m, o.max_lower_m);
  std::optional<PawChoice> choice;
  if (!o.choose.empty()) {
    choice = choose_reaching_paw(
        *model, joints, Eigen::Vector3d(o.choose[0], o.choose[1], o.choose[2]), o.margin_m);
  }
  if (o.json) {
    nlohmann::json feet = nlohmann::json::object();
    for (const Leg leg : kAllLegs) {
      const std::size_t i = static_cast<std::size_t>(leg);
      const LegAngles q = leg_angles(s.joints_after, leg);
      feet[std::string(leg_name(leg))] = {{"lifted", leg == lift},
                                          {"joints_rad", {q[0], q[1], q[2]}},
                                          {"ball_centre_m", vec(s.ball_centre_after_m[i])},
                                          {"contact_m", vec(s.contact_after_m[i])}};
    }
    nlohmann::json out = {{"lift", o.lift},
                          {"posture", posture},
                          {"margin_required_m", o.margin_m},
                          {"status", std::string(shift_status_name(s.status))},
                          {"reason", s.reason},
                          {"com_before_m", vec(s.com_before_m)},
                          {"com_after_m", vec(s.com_after_m)},
                          {"margin_before_m", s.margin_before_m},
                          {"margin_after_m", s.margin_after_m},
                          {"shift_m", vec(s.shift_m)},
                          {"lowered_m", s.lowered_m},
                          {"floor_normal", vec(s.stance.floor.normal)},
                          {"floor_offset_m", s.stance.floor.offset_m},
                          {"feet_after", feet},
                          {"robot", o.robot}};
    if (choice) {
      nlohmann::json options = nlohmann::json::array();
      for (const PawOption& p : choice->options) {
        options.push_back(
            {{"leg", std::string(leg_name(p.leg))},
             {"usable", p.usable},
             {"distance_m", p.distance_m},
             {"shift_m", vec(p.balance.shift_m)},
             {"ik_status", std::string(ik_status_name(p.reach.status))},
             {"joints_rad", {p.reach.angles_rad[0], p.reach.angles_rad[1], p.reach.angles_rad[2]}},
             {"reason", p.reason}});
      }
      out["choose_paw"] = {{"target_m", o.choose},
                           {"chosen", choice->chosen ? std::string(leg_name(*choice->chosen)) : ""},
                           {"reason", choice->reason},
                           {"options", options}};
    }
    cli::print_json(out);
  } else {
    std::printf("lift %s from posture '%s', margin %.1f mm: %s\n", o.lift.c_str(), posture.c_str(),
                o.margin_m * 1e3, std::string(shift_status_name(s.status)).c_str());
    std::printf("  %s\n", s.reason.c_str());
    std::printf("  COM before  %9.5f %9.5f %9.5f m, margin %+.4f m\n", s.com_before_m.x(),
                s.com_before_m.y(), s.com_before_m.z(), s.margin_before_m);
    if (s.ok()) {
      std::printf("  COM after   %9.5f %9.5f %9.5f m, margin %+.4f m\n", s.com_after_m.x(),
                  s.com_after_m.y(), s.com_after_m.z(), s.margin_after_m);
      std::printf("  body shift  %9.5f %9.5f %9.5f m (lowered %.4f m)\n", s.shift_m.x(),
                  s.shift_m.y(), s.shift_m.z(), s.lowered_m);
      for (const Leg leg : kAllLegs) {
        if (leg == lift) continue;
        const std::size_t i = static_cast<std::size_t>(leg);
        const LegAngles q = leg_angles(s.joints_after, leg);
        std::printf("  %s contact  %9.5f %9.5f %9.5f m  joints %8.5f %8.5f %8.5f rad\n",
                    std::string(leg_name(leg)).c_str(), s.contact_after_m[i].x(),
                    s.contact_after_m[i].y(), s.contact_after_m[i].z(), q[0], q[1], q[2]);
      }
    }
    if (choice) {
      std::printf("reach (%.4f, %.4f, %.4f) m: %s\n", o.choose[0], o.choose[1], o.choose[2],
                  choice->chosen ? std::string(leg_name(*choice->chosen)).c_str() : "no paw");
      std::printf("  %s\n", choice->reason.c_str());
    }
  }
  if (!s.ok() || (choice && !choice->chosen)) throw cli::CommandExit{1, ""};
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->robot = default_robot_description_path(PAWPRINT_SOURCE_DIR).string();
  CLI::App* cmd = app.add_subcommand(
      "balance", "Body shift that keeps the COM inside the other three feet when a paw lifts");
  cmd->add_option("--lift", o->lift, "the paw to lift: LF, RF, LH or RH")
      ->check(CLI::IsMember({"LF", "RF", "LH", "RH"}))
      ->capture_default_str();
  cmd->add_option("--margin-m", o->margin_m, "required COM margin inside the triangle (m)")
      ->check(CLI::Range(0.0, 0.2))
      ->capture_default_str();
  cmd->add_option("--max-lower-m", o->max_lower_m, "how far the body may come down (m)")
      ->check(CLI::Range(0.0, 0.1))
      ->capture_default_str();
  cmd->add_option("--posture", o->posture, "posture of the robot description (default: its own)");
  cmd->add_option("--choose-paw", o->choose,
                  "also pick the front paw for this floor point X Y Z (m)")
      ->expected(3);
  cmd->add_option("--robot", o->robot, "robot description")->capture_default_str();
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(balance, setup);
