// SPDX-License-Identifier: Apache-2.0
// `pawprint map-accuracy --config CONFIG --world W --head TILT,PAN,NOD [--samples N] [--seed S]
// [--json]`: measures the config's mapping plugin in the simulator against the supervisor's truth
// (sim::measure_accuracy): marks placed uniformly over the floor within 40 cm of the front
// shoulders, (a) true pixel → mapper, (b) rendered image → the config's detector → mapper.
// Exit 2 for bad input.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/sim/floor_survey.hpp"

namespace {

struct Options {
  std::string config;
  std::string world;
  std::vector<double> head;
  int samples = 200;
  std::uint64_t seed = 1;
  double range_m = 0.40;
  double near_m = 0.25;
  bool json = false;
};

nlohmann::json to_json(const pawprint::sim::ErrorStats& s) {
  return {{"count", s.count}, {"median_m", s.median_m}, {"p95_m", s.p95_m}, {"max_m", s.max_m}};
}

std::string row(const std::string& name, const pawprint::sim::ErrorStats& s) {
  return fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} |\n", name, s.count, 1e3 * s.median_m,
                     1e3 * s.p95_m, 1e3 * s.max_m);
}

void run(const Options& o) {
  using namespace pawprint;
  SimClock clock;
  std::unique_ptr<Pipeline> pipeline = cli::load_pipeline_or_exit(o.config, clock);
  const FloorMapper* mapper = pipeline->mapper();
  if (mapper == nullptr)
    throw cli::CommandExit{2, o.config + ": the config has no pipeline.mapping"};
  const auto robot = cli::robot_or_exit(*pipeline, o.config);
  Diagnostics d;
  auto world = sim::load_world(o.world, d);
  if (!world) throw cli::CommandExit{2, d.to_string()};
  pipeline->activate();
  const JointVector joints = cli::posture_with_head(*robot, "", o.head);
  sim::FloorSurvey survey(pipeline->robot(), *world, joints);
  sim::AccuracyOptions opt;
  opt.samples = o.samples;
  opt.seed = o.seed;
  opt.range_m = o.range_m;
  opt.near_m = o.near_m;
  opt.mark = pipeline->mark_model();
  const sim::AccuracyReport r = sim::measure_accuracy(survey, *mapper, pipeline->detector(), opt);
  pipeline->deactivate();
  if (o.json) {
    cli::print_json({{"placed", r.placed},
                     {"true_pixel", to_json(r.true_pixel)},
                     {"true_pixel_near", to_json(r.true_pixel_near)},
                     {"detected", to_json(r.detected)},
                     {"detected_near", to_json(r.detected_near)},
                     {"not_mapped_true", r.not_mapped_true},
                     {"not_detected", r.not_detected},
                     {"not_mapped_detected", r.not_mapped_detected},
                     {"floor_check",
                      {{"checked", r.floor_checked},
                       {"whole", r.floor_whole},
                       {"plausible", r.floor_plausible},
                       {"elongation", to_json(r.floor_elongation)},
                       {"size_error", to_json(r.floor_size_error)},
                       {"rejections", r.floor_rejections}}}});
    return;
  }
  std::cout << fmt::format(
      "{} marks placed within {:.0f} cm of the front shoulders ({}: seed {})\n", r.placed,
      100 * o.range_m, o.world, o.seed);
  std::cout << "| input | n | median mm | p95 mm | max mm |\n|---|---|---|---|---|\n";
  std::cout << row(fmt::format("true pixel, ≤ {:.0f} cm", 100 * o.near_m), r.true_pixel_near)
            << row(fmt::format("true pixel, ≤ {:.0f} cm", 100 * o.range_m), r.true_pixel);
  if (pipeline->detector() != nullptr) {
    std::cout << row(fmt::format("detector, ≤ {:.0f} cm", 100 * o.near_m), r.detected_near)
              << row(fmt::format("detector, ≤ {:.0f} cm", 100 * o.range_m), r.detected);
  }
  std::cout << fmt::format(
      "not mapped (true pixel): {}; not detected: {}; detected, not mapped: {}\n",
      r.not_mapped_true, r.not_detected, r.not_mapped_detected);
  if (opt.mark != nullptr) {
    std::cout << fmt::format(
        "floor check (mark: model): {} checked, {} judged whole, {} plausible; elongation median "
        "{:.3f}, p95 {:.3f}, max {:.3f}; size error of the whole ones median {:.1f} mm, p95 {:.1f} "
        "mm\n",
        r.floor_checked, r.floor_whole, r.floor_plausible, r.floor_elongation.median_m,
        r.floor_elongation.p95_m, r.floor_elongation.max_m, 1e3 * r.floor_size_error.median_m,
        1e3 * r.floor_size_error.p95_m);
    for (const std::string& why : r.floor_rejections) std::cout << "  rejected: " << why << "\n";
  }
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "map-accuracy", "Measure the config's mapper (and detector) against simulator ground truth");
  cmd->add_option("--config", o->config, "Config with pipeline.mapping (and detection)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--world", o->world, "World file (floor, lighting, first mark)")
      ->required()
      ->check(CLI::ExistingFile);
  pawprint::cli::add_head_option(*cmd, o->head);
  cmd->add_option("--samples", o->samples, "Marks to place")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  cmd->add_option("--range-m", o->range_m, "Farthest mark from the nearer shoulder")
      ->capture_default_str();
  cmd->add_option("--near-m", o->near_m, "Range of the 'near' rows")->capture_default_str();
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(map_accuracy, setup);
