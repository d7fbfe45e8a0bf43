// SPDX-License-Identifier: Apache-2.0
// `pawprint calibrate --world W [--head T,P,N]... [--out FRAGMENT.yaml]`: intrinsic calibration
// in the simulator. At each head pose (default: three poses) the supervisor's floor survey gives
// pixel / floor-point pairs; with the camera pose from the head-chain kinematics,
// calibration::fit_intrinsics solves fx, fy, cx, cy by least squares and reports the reprojection
// error. `pawprint calibrate --pairs FILE --head T,P,N ...`: the same from measured pairs (one per
// line: `u v x y z`, pixels and body-frame metres; `#` comments), e.g. from a real robot. Writes a
// config fragment for the calibration plugin (stdout, or --out). Exit 2 for bad input.
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/calibration/intrinsics_fit.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/sim/floor_survey.hpp"
#include "progress_bar.hpp"

namespace {

using namespace pawprint;

struct Options {
  std::string robot;
  std::string world;
  std::string pairs;
  std::vector<std::string> heads;
  std::string out;
  double step_px = 12.0;
};

HeadAngles parse_head(const std::string& text) {
  std::stringstream s(text);
  std::vector<double> v;
  std::string item;
  while (std::getline(s, item, ',')) {
    try {
      v.push_back(std::stod(item));
    } catch (const std::exception&) {
      v.clear();
      break;
    }
  }
  if (v.size() != 3) throw cli::CommandExit{2, "--head " + text + ": needs TILT,PAN,NOD (rad)"};
  return {v[0], v[1], v[2]};
}

std::vector<calibration::IntrinsicsObservation> read_pairs(const std::string& file,
                                                           const CameraPose& camera) {
  std::ifstream in(file);
  if (!in) throw cli::CommandExit{2, file + ": cannot open"};
  std::vector<calibration::IntrinsicsObservation> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::stringstream s(line);
    calibration::IntrinsicsObservation o;
    if (!(s >> o.pixel_px.x())) continue;  // blank or comment
    if (!(s >> o.pixel_px.y() >> o.point_m.x() >> o.point_m.y() >> o.point_m.z())) {
      throw cli::CommandExit{2, fmt::format("{}:{}: expected `u v x y z`", file, n)};
    }
    o.camera = camera;
    out.push_back(o);
  }
  return out;
}

void run(const Options& o) {
  Diagnostics d;
  const auto robot = load_robot_model(
      o.robot.empty() ? default_robot_description_path() : std::filesystem::path(o.robot), d);
  if (!robot) throw cli::CommandExit{2, d.to_string()};
  std::vector<HeadAngles> heads;
  for (const std::string& h : o.heads) heads.push_back(parse_head(h));
  const JointVector stand = robot->default_posture();
  std::vector<calibration::IntrinsicsObservation> obs;
  std::optional<PinholeIntrinsics> truth;
  if (!o.pairs.empty()) {
    if (heads.size() != 1) throw cli::CommandExit{2, "--pairs needs exactly one --head"};
    obs = read_pairs(o.pairs, view_geometry(*robot, stand, heads[0]).camera);
  } else {
    if (o.world.empty()) throw cli::CommandExit{2, "give --world (simulator) or --pairs FILE"};
    auto world = sim::load_world(o.world, d);
    if (!world) throw cli::CommandExit{2, d.to_string()};
    if (heads.empty()) heads = {{-1.0, 0.0, 0.0}, {-0.6, 0.5, 0.0}, {-0.8, -0.6, 0.3}};
    for (const HeadAngles& h : heads) {
      JointVector joints = stand;
      set_head_angles(joints, h);
      sim::FloorSurvey survey(robot, *world, joints);
      truth = survey.rendered_intrinsics();
      const CameraPose camera = view_geometry(*robot, joints, h).camera;
      const auto targets = survey.pixel_grid_targets(o.step_px, 1.0);
      cli::ProgressBar bar(fmt::format("head ({}, {}, {})", h.tilt_rad, h.pan_rad, h.nod_rad),
                           static_cast<long>(targets.size()));
      for (std::size_t i = 0; i < targets.size(); ++i) {
        if (const auto s = survey.observe(targets[i]))
          obs.push_back({s->pixel_px, s->floor_m, camera});
        bar.tick(static_cast<long>(i + 1));
      }
    }
  }
  calibration::IntrinsicsFit fit;
  try {
    fit = calibration::fit_intrinsics(obs);
  } catch (const std::invalid_argument& e) {
    throw cli::CommandExit{2, e.what()};
  }
  const PinholeIntrinsics& k = robot->camera().intrinsics();
  std::string fragment = fmt::format(
      "# pawprint calibrate: {} observations, reprojection rms {:.3f} px, max {:.3f} px\n"
      "pipeline:\n  mapping:\n    plugin: calibration\n    params:\n      intrinsics: params\n"
      "      fx_px: {:.4f}\n      fy_px: {:.4f}\n      cx_px: {:.4f}\n      cy_px: {:.4f}\n"
      "      width_px: {}\n      height_px: {}\n",
      fit.used, fit.rms_reprojection_px, fit.max_reprojection_px, fit.fx_px, fit.fy_px, fit.cx_px,
      fit.cy_px, k.width_px, k.height_px);
  if (o.out.empty()) {
    std::cout << fragment;
  } else {
    std::ofstream file(o.out);
    file << fragment;
    if (!file) throw cli::CommandExit{2, o.out + ": cannot write"};
    std::cout << o.out << ": " << fragment.substr(0, fragment.find('\n')) << "\n";
  }
  if (truth) {
    auto pct = [](double a, double b) { return 100.0 * (a - b) / b; };
    std::cerr << fmt::format(
        "rendered camera: fx {:.4f} fy {:.4f} cx {:.4f} cy {:.4f}; fit off by {:+.3f}% {:+.3f}% "
        "{:+.3f} px {:+.3f} px\n",
        truth->fx_px, truth->fy_px, truth->cx_px, truth->cy_px, pct(fit.fx_px, truth->fx_px),
        pct(fit.fy_px, truth->fy_px), fit.cx_px - truth->cx_px, fit.cy_px - truth->cy_px);
  }
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Estimate the camera intrinsics (simulator survey or measured pairs)");
  cmd->add_option("--world", o->world, "World for the simulator survey")->check(CLI::ExistingFile);
  cmd->add_option("--pairs", o->pairs, "File of `u v x y z` pairs instead of the simulator")
      ->check(CLI::ExistingFile);
  cmd->add_option("--head", o->heads, "Head TILT,PAN,NOD (rad); repeat for several poses");
  cmd->add_option("--robot", o->robot, "Robot description (default configs/robots/ers7.yaml)");
  cmd->add_option("--step-px", o->step_px, "Pixel spacing of the survey")->capture_default_str();
  cmd->add_option("--out", o->out, "Write the config fragment here (default: stdout)");
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(calibrate, setup);
