// SPDX-License-Identifier: Apache-2.0
// `pawprint build-lut --world W --head TILT,PAN,NOD --out FILE [--robot R] [--step-px S]`:
// builds a lookup table for the `lookup_table` mapper in the simulator, the origin report's way
// (docs/background.md §8): the
// supervisor moves a small disc over the floor in front of the camera (one position per pixel of
// a grid every S pixels), each rendered frame gives the pixel that sees it, and the table is
// filled from those samples (lookup_table::fill_from_samples). Progress on stderr. Exit 2 for bad
// input, 1 if too few samples were seen.
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/lookup_table/table.hpp"
#include "pawprint/sim/floor_survey.hpp"
#include "progress_bar.hpp"

namespace {

struct Options {
  std::string robot;
  std::string world;
  std::vector<double> head;
  std::string out;
  double step_px = 3.0;
  double max_range_m = 1.0;
  std::string posture;
};

void run(const Options& o) {
  using namespace pawprint;
  Diagnostics d;
  const auto robot = load_robot_model(
      o.robot.empty() ? default_robot_description_path() : std::filesystem::path(o.robot), d);
  auto world = sim::load_world(o.world, d);
  if (!robot || !world) throw cli::CommandExit{2, d.to_string()};
  const JointVector joints = cli::posture_with_head(*robot, o.posture, o.head);
  const HeadAngles head = head_angles(joints);

  sim::FloorSurvey survey(robot, *world, joints);
  const auto targets = survey.pixel_grid_targets(o.step_px, o.max_range_m);
  std::vector<lookup_table::Sample> samples;
  {
    cli::ProgressBar bar("build-lut", static_cast<long>(targets.size()));
    for (std::size_t i = 0; i < targets.size(); ++i) {
      if (auto s = survey.observe(targets[i])) {
        samples.push_back({s->pixel_px, s->floor_m.head<2>()});
      }
      bar.tick(static_cast<long>(i + 1));
    }
    bar.finish();
    std::cerr << fmt::format("rendered {} frames in {:.1f} s, {} samples seen\n", targets.size(),
                             bar.elapsed_s(), samples.size());
  }
  if (samples.size() < 20) {
    throw cli::CommandExit{1, fmt::format("only {} samples were seen: does the camera see the "
                                          "floor at this head pose?",
                                          samples.size())};
  }
  const PinholeIntrinsics& k = robot->camera().intrinsics();
  lookup_table::TableHeader h;
  h.width_px = k.width_px;
  h.height_px = k.height_px;
  h.head = head;
  h.floor = survey.view().floor;
  h.body_height_m = survey.body_height_m();
  h.fx_px = k.fx_px;
  h.fy_px = k.fy_px;
  h.cx_px = k.cx_px;
  h.cy_px = k.cy_px;
  h.robot = robot->description().name;
  h.world = world->name;
  h.samples = static_cast<int>(samples.size());
  lookup_table::FillOptions fill;
  fill.radius_px = 4.0 * o.step_px;
  h.built_by = fmt::format(
      "pawprint build-lut: mujoco_sim survey, disc every {} px to {} m, posture {}, local "
      "homography fill radius {} px",
      o.step_px, o.max_range_m, o.posture.empty() ? "default" : o.posture, fill.radius_px);
  lookup_table::LookupTable table(h);
  lookup_table::fill_from_samples(table, samples, fill);
  try {
    table.write(o.out);
  } catch (const std::exception& e) {
    throw cli::CommandExit{2, e.what()};
  }
  std::cout << fmt::format("{}: {}x{} table, {} valid cells, from {} samples\n", o.out,
                           table.width(), table.height(), table.valid_cells(), samples.size());
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "build-lut", "Build a lookup table for the lookup_table mapper in the simulator");
  cmd->add_option("--world", o->world, "World file (floor and lighting; configs/worlds/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  pawprint::cli::add_head_option(*cmd, o->head);
  cmd->add_option("--out", o->out, "Table file to write")->required();
  cmd->add_option("--robot", o->robot, "Robot description (default configs/robots/ers7.yaml)");
  cmd->add_option("--posture", o->posture, "Posture of the description (default: its default)");
  cmd->add_option("--step-px", o->step_px, "Pixel spacing of the disc positions")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 40.0));
  cmd->add_option("--max-range-m", o->max_range_m, "Farthest floor point surveyed")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 10.0));
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(build_lut, setup);
