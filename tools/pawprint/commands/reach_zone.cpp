// SPDX-License-Identifier: Apache-2.0
// `pawprint reach-zone --config C [--posture P] [--json] [--png FILE] [--cell-mm X]
//                      [--extent-mm X] [--mark-mm X] [--reach-margin-mm X] [--head T,P,N]...`
// `pawprint reach-zone --config C --search [--json] [--top N]`
// The reach zone of a posture (plugins/skills/support/include/pawprint/skills/reach_zone.hpp):
// per front paw the floor area it can reach (balance shift, the whole lift → hover → lower path by
// the config's reach instance) and the area the head camera sees whole, and where both hold.
// The posture defaults to the one the config's behaviour starts in (the `posture` of its initial
// state's parameters), else the description's default. The reach path's lift/press and the
// balance margin come from the behaviour's locate_mark state when it has one.
// --search: the stance search (body height, pitch, front and hind paw positions;
// pawprint/skills/stance_search.hpp), its grid replaced by --heights-mm ... --hind-x-mm. Exit 0
// when both paws have a usable area, 1 when one is empty, 2 for bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/config_node.hpp"
#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/skills/reach_zone.hpp"
#include "pawprint/skills/stance_search.hpp"
#include "pawprint/vision/image_io.hpp"

namespace {

using namespace pawprint;

struct Options {
  std::string config;
  std::string posture;
  std::string png;
  double cell_mm = 2.5;
  double extent_mm = 100.0;
  double mark_mm = 40.0;
  double reach_margin_mm = skills::ReachZoneOptions{}.reach_margin_m * 1e3;
  double px_per_m = 2500.0;
  std::vector<std::string> heads;
  bool json = false;
  bool search = false;
  int top = 5;
  // --search grid (empty: the defaults of stance_search.hpp).
  std::vector<double> heights_mm, pitches_rad, front_x_mm, front_out_mm, hind_x_mm;
};

std::vector<double> metres(const std::vector<double>& mm, const std::vector<double>& fallback) {
  if (mm.empty()) return fallback;
  std::vector<double> out;
  for (double v : mm) out.push_back(v * 1e-3);
  return out;
}

/// What the behaviour definition of the config says: the initial state's posture, locate_mark's
/// path and margin. Missing pieces stay empty; this never fails (the pipeline loaded already).
struct BehaviourHints {
  std::string posture;
  std::string source;  ///< where the posture came from
  std::optional<double> margin_m, lift_m, press_m;
};

BehaviourHints read_behaviour(const std::string& config) {
  BehaviourHints h;
  Diagnostics d;
  const std::optional<ConfigNode> root = load_yaml_file(config, d);
  if (!root) return h;
  const ConfigNode def = (*root)["behavior"]["params"]["definition"];
  if (!def.present() || !def.is_scalar()) return h;
  const std::filesystem::path file = def.resolve_path(*def.as_string());
  const std::optional<ConfigNode> b = load_yaml_file(file, d);
  if (!b) return h;
  const ConfigNode initial = (*b)["initial"];
  const ConfigNode states = (*b)["states"];
  if (!states.is_sequence()) return h;
  const std::string first = initial.is_scalar() ? initial.as_string().value_or("") : "";
  for (const ConfigNode& s : states.elements()) {
    const std::string name = s["name"].is_scalar() ? s["name"].as_string().value_or("") : "";
    const std::string skill = s["skill"].is_scalar() ? s["skill"].as_string().value_or("") : "";
    const ConfigNode p = s["params"];
    if (name == first && p["posture"].is_scalar()) {
      h.posture = p["posture"].as_string().value_or("");
      h.source = file.string() + ": state '" + name + "'";
    }
    if (skill == "locate_mark" && !h.lift_m) {
      if (p["margin_m"].is_scalar()) h.margin_m = p["margin_m"].as_number();
      if (p["lift_m"].is_scalar()) h.lift_m = p["lift_m"].as_number();
      if (p["press_m"].is_scalar()) h.press_m = p["press_m"].as_number();
    }
  }
  return h;
}

/// Run-length rows of the cells that have all bits of `flag`: [iy, ix_first, ix_last] each.
nlohmann::json runs(const skills::PawZone& z, std::uint8_t flag) {
  nlohmann::json out = nlohmann::json::array();
  for (int iy = 0; iy < z.ny; ++iy) {
    int start = -1;
    for (int ix = 0; ix <= z.nx; ++ix) {
      const bool on =
          ix < z.nx && (z.cells[static_cast<std::size_t>(iy * z.nx + ix)] & flag) == flag;
      if (on && start < 0) start = ix;
      if (!on && start >= 0) {
        out.push_back({iy, start, ix - 1});
        start = -1;
      }
    }
  }
  return out;
}

/// Extent of the usable cells: x/y ranges (cell centres), floor coordinates.
struct Extent {
  bool any = false;
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
};
Extent usable_extent(const skills::PawZone& z) {
  Extent e;
  for (int iy = 0; iy < z.ny; ++iy) {
    for (int ix = 0; ix < z.nx; ++ix) {
      if ((z.cells[static_cast<std::size_t>(iy * z.nx + ix)] & skills::kUsable) !=
          skills::kUsable) {
        continue;
      }
      const Eigen::Vector2d c = z.centre(ix, iy);
      e.lo = e.any ? e.lo.cwiseMin(c) : c;
      e.hi = e.any ? e.hi.cwiseMax(c) : c;
      e.any = true;
    }
  }
  return e;
}

nlohmann::json v2(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

void run_zone(const Options& o, const RobotModel& robot, const skills::SolverLookup& solvers,
              const JointVector& joints, const std::string& posture, const std::string& source,
              const skills::ReachZoneOptions& zo) {
  skills::ReachZone zone;
  try {
    zone = skills::compute_reach_zone(robot, joints, solvers, zo);
  } catch (const std::invalid_argument& e) {
    throw cli::CommandExit{2, o.config + ": posture '" + posture + "': " + e.what()};
  }
  zone.posture = posture;
  if (!o.png.empty()) {
    try {
      vision::write_image(o.png, skills::draw_reach_zone(zone, {}, {}, o.px_per_m));
    } catch (const std::exception& e) {
      throw cli::CommandExit{2, e.what()};
    }
  }
  const bool empty = std::any_of(zone.paws.begin(), zone.paws.end(),
                                 [](const skills::PawZone& z) { return z.usable_cm2 <= 0.0; });
  if (o.json) {
    nlohmann::json paws = nlohmann::json::array();
    for (const skills::PawZone& z : zone.paws) {
      const Extent e = usable_extent(z);
      nlohmann::json p = {{"leg", std::string(leg_name(z.leg))},
                          {"contact_m", v2(z.contact_m)},
                          {"reachable_cm2", z.reachable_cm2},
                          {"visible_cm2", z.visible_cm2},
                          {"usable_cm2", z.usable_cm2},
                          {"shift_m", z.balance.shift_m.norm()},
                          {"reason", z.reason},
                          {"grid",
                           {{"origin_m", v2(z.origin_m)},
                            {"cell_m", z.cell_m},
                            {"nx", z.nx},
                            {"ny", z.ny},
                            {"reachable", runs(z, skills::kReachable)},
                            {"visible", runs(z, skills::kVisible)},
                            {"usable", runs(z, skills::kUsable)}}}};
      if (e.any) {
        p["usable_extent_m"] = {{"x", {e.lo.x(), e.hi.x()}}, {"y", {e.lo.y(), e.hi.y()}}};
        p["usable_extent_from_paw_m"] = {
            {"x", {e.lo.x() - z.contact_m.x(), e.hi.x() - z.contact_m.x()}},
            {"y", {e.lo.y() - z.contact_m.y(), e.hi.y() - z.contact_m.y()}}};
      }
      paws.push_back(p);
    }
    nlohmann::json feet = nlohmann::json::object();
    for (const Leg leg : kAllLegs) {
      feet[std::string(leg_name(leg))] =
          v2(zone.floor.to_2d(zone.stance.contact_m[static_cast<std::size_t>(leg)]));
    }
    cli::print_json({{"config", o.config},
                     {"posture", posture},
                     {"feet_floor_m", feet},
                     {"posture_from", source},
                     {"body_height_m", zone.stance.body_height_m},
                     {"pitch_rad", zone.stance.pitch_rad},
                     {"cell_m", zo.cell_m},
                     {"extent_m", zo.extent_m},
                     {"mark_size_m", zo.mark_size_m},
                     {"paws", paws},
                     {"png", o.png}});
  } else {
    std::printf(
        "reach zone of posture '%s' (%s), body %.1f mm high, pitch %.3f rad; %.1f mm "
        "cells, mark %.0f mm\n",
        posture.c_str(), source.c_str(), zone.stance.body_height_m * 1e3, zone.stance.pitch_rad,
        zo.cell_m * 1e3, zo.mark_size_m * 1e3);
    for (const skills::PawZone& z : zone.paws) {
      std::printf(
          "  %s: reachable %6.1f cm2, visible %6.1f cm2, usable %6.1f cm2 (weight shift "
          "%.1f mm)\n",
          std::string(leg_name(z.leg)).c_str(), z.reachable_cm2, z.visible_cm2, z.usable_cm2,
          z.balance.shift_m.norm() * 1e3);
      if (!z.reason.empty()) std::printf("    %s\n", z.reason.c_str());
      const Extent e = usable_extent(z);
      if (e.any) {
        std::printf(
            "    usable x %.3f..%.3f m, y %.3f..%.3f m (floor); from the paw x %+.3f..%+.3f"
            " m, y %+.3f..%+.3f m\n",
            e.lo.x(), e.hi.x(), e.lo.y(), e.hi.y(), e.lo.x() - z.contact_m.x(),
            e.hi.x() - z.contact_m.x(), e.lo.y() - z.contact_m.y(), e.hi.y() - z.contact_m.y());
      }
    }
    if (!o.png.empty()) std::printf("picture: %s\n", o.png.c_str());
  }
  if (empty) {
    throw cli::CommandExit{
        1, "reach zone: a front paw has no usable area in posture '" + posture + "'"};
  }
}

/// Floor coordinates of each foot of `joints`.
std::array<Eigen::Vector2d, 4> feet_2d(const RobotModel& robot, const JointVector& joints) {
  const Stance s = compute_stance(robot, joints);
  const FloorFrame f = floor_frame(s.floor);
  std::array<Eigen::Vector2d, 4> out;
  for (const Leg leg : kAllLegs) {
    out[static_cast<std::size_t>(leg)] = f.to_2d(s.contact_m[static_cast<std::size_t>(leg)]);
  }
  return out;
}

void run_search(const Options& o, const RobotModel& robot, const skills::SolverLookup& solvers,
                const skills::ReachZoneOptions& zo) {
  skills::StanceSearchOptions so;
  so.zone = zo;
  so.keep = o.top;
  so.fine_cell_m = zo.cell_m;
  so.body_heights_m = metres(o.heights_mm, so.body_heights_m);
  if (!o.pitches_rad.empty()) so.pitches_rad = o.pitches_rad;
  so.front_x_m = metres(o.front_x_mm, so.front_x_m);
  so.front_out_m = metres(o.front_out_mm, so.front_out_m);
  so.hind_x_m = metres(o.hind_x_mm, so.hind_x_m);
  so.progress = [](std::size_t done, std::size_t total) {
    if (done % 100 == 0 || done == total) {
      std::fprintf(stderr, "\rstance search: %zu / %zu", done, total);
      if (done == total) std::fprintf(stderr, "\n");
    }
  };
  const auto& postures = robot.description().postures;
  const JointVector seed =
      postures.count("reach_crouch") != 0 ? robot.posture("reach_crouch") : robot.default_posture();
  so.transition_from = robot.default_posture();  // where the robot stands up in
  const skills::StanceSearch r = skills::search_stances(robot, solvers, so, seed);
  nlohmann::json best = nlohmann::json::array();
  if (!o.json) {
    std::printf(
        "stance search: %zu candidates, %zu with every leg inside its limits, %zu with the "
        "%.0f mm balance margin; %zu of the best dropped (no planted transition from the "
        "default posture '%s'); best by the smaller paw's usable area (%.1f mm cells):\n",
        r.candidates, r.built, r.balanced, so.balance_margin_m * 1e3, r.no_transition,
        robot.description().default_posture.c_str(), so.fine_cell_m * 1e3);
  }
  for (std::size_t i = 0; i < r.best.size(); ++i) {
    const skills::StanceResult& s = r.best[i];
    const auto feet = feet_2d(robot, s.joints);
    nlohmann::json joints = nlohmann::json::object();
    nlohmann::json feet_j = nlohmann::json::object();
    for (const Leg leg : kAllLegs) {
      const LegAngles q = leg_angles(s.joints, leg);
      joints[std::string(leg_name(leg))] = {q[0], q[1], q[2]};
      feet_j[std::string(leg_name(leg))] = v2(feet[static_cast<std::size_t>(leg)]);
    }
    best.push_back({{"body_height_m", s.params.body_height_m},
                    {"pitch_rad", s.params.pitch_rad},
                    {"front_x_from_j1_m", s.params.front_x_m},
                    {"front_out_m", s.params.front_out_m},
                    {"hind_x_behind_origin_m", s.params.hind_x_m},
                    {"four_foot_margin_m", s.four_foot_margin_m},
                    {"coarse_min_usable_cm2", s.coarse_min_usable_cm2},
                    {"usable_cm2", s.usable_cm2},
                    {"reachable_cm2", s.reachable_cm2},
                    {"visible_cm2", s.visible_cm2},
                    {"shift_m", s.shift_m},
                    {"transition_stages", s.transition_stages},
                    {"feet_floor_m", feet_j},
                    {"joints_rad", joints}});
    if (!o.json) {
      std::printf(
          "%zu. usable LF %.1f / RF %.1f cm2 (reachable %.1f / %.1f, visible %.1f / %.1f; "
          "coarse %.1f): body %.1f mm, pitch %.3f rad, front paws %+.1f mm from J1, %+.1f "
          "mm out, hind paws %.1f mm behind the origin; margin %.1f mm; shift LF %.1f / RF "
          "%.1f mm; planted transition in %d step(s) per foot\n",
          i + 1, s.usable_cm2[0], s.usable_cm2[1], s.reachable_cm2[0], s.reachable_cm2[1],
          s.visible_cm2[0], s.visible_cm2[1], s.coarse_min_usable_cm2, s.params.body_height_m * 1e3,
          s.params.pitch_rad, s.params.front_x_m * 1e3, s.params.front_out_m * 1e3,
          s.params.hind_x_m * 1e3, s.four_foot_margin_m * 1e3, s.shift_m[0] * 1e3,
          s.shift_m[1] * 1e3, s.transition_stages);
      for (const Leg leg : kAllLegs) {
        const LegAngles q = leg_angles(s.joints, leg);
        std::printf("     %s: %.4f %.4f %.4f rad\n", std::string(leg_name(leg)).c_str(), q[0], q[1],
                    q[2]);
      }
    }
  }
  if (o.json) {
    cli::print_json({{"candidates", r.candidates},
                     {"built", r.built},
                     {"balanced", r.balanced},
                     {"no_transition", r.no_transition},
                     {"coarse_cell_m", so.coarse_cell_m},
                     {"fine_cell_m", so.fine_cell_m},
                     {"best", best}});
  }
  if (r.best.empty() || r.best.front().min_usable_cm2() <= 0.0) {
    throw cli::CommandExit{1, "stance search: no stance with a usable area for both paws"};
  }
}

void run(const Options& o) {
  SimClock clock;
  const auto pipeline = cli::load_pipeline_or_exit(o.config, clock);
  const auto robot = cli::robot_or_exit(*pipeline, o.config);
  const skills::SolverLookup solvers = skills::solvers_of(*pipeline);
  const BehaviourHints hints = read_behaviour(o.config);
  skills::ReachZoneOptions zo;
  zo.cell_m = o.cell_mm * 1e-3;
  zo.extent_m = o.extent_mm * 1e-3;
  zo.mark_size_m = o.mark_mm * 1e-3;
  zo.reach_margin_m = o.reach_margin_mm * 1e-3;
  if (hints.margin_m) zo.margin_m = *hints.margin_m;
  if (hints.lift_m) zo.path.lift_m = *hints.lift_m;
  if (hints.press_m) zo.path.press_m = *hints.press_m;
  for (const std::string& h : o.heads) {
    HeadAngles a;
    if (std::sscanf(h.c_str(), "%lf,%lf,%lf", &a.tilt_rad, &a.pan_rad, &a.nod_rad) != 3) {
      throw cli::CommandExit{2, "--head " + h + ": expected TILT,PAN,NOD (radians)"};
    }
    const std::pair<JointId, double> parts[] = {{JointId::head_tilt, a.tilt_rad},
                                                {JointId::head_pan, a.pan_rad},
                                                {JointId::head_nod, a.nod_rad}};
    for (const auto& [joint, q] : parts) {
      if (!robot->limits(joint).contains(q)) {
        throw cli::CommandExit{
            2, "--head " + h + ": " + std::string(joint_name(joint)) + " outside its limits"};
      }
    }
    zo.head_poses.push_back(a);
  }
  // Without --head: the poses the config's mapper maps from (lookup tables), or any pose.
  if (zo.head_poses.empty()) zo.head_poses = skills::mapper_head_poses(*pipeline);
  if (o.search) {
    run_search(o, *robot, solvers, zo);
    return;
  }
  std::string posture = o.posture, source = "--posture";
  if (posture.empty()) {
    posture = hints.posture.empty() ? robot->description().default_posture : hints.posture;
    source = hints.posture.empty() ? "the description's default" : hints.source;
  }
  JointVector joints;
  try {
    joints = robot->posture(posture);
  } catch (const std::out_of_range& e) {
    throw cli::CommandExit{2, e.what()};
  }
  run_zone(o, *robot, solvers, joints, posture, source, zo);
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "reach-zone", "Where each front paw can reach and the camera sees the mark whole (cm2)");
  cmd->add_option("--config", o->config, "pipeline config (robot, reach instances, behaviour)")
      ->required();
  cmd->add_option("--posture", o->posture,
                  "posture of the robot description (default: the behaviour's initial one)");
  cmd->add_option("--cell-mm", o->cell_mm, "grid cell (mm)")
      ->check(CLI::Range(0.5, 20.0))
      ->capture_default_str();
  cmd->add_option("--extent-mm", o->extent_mm, "half-width of the window around each paw (mm)")
      ->check(CLI::Range(10.0, 300.0))
      ->capture_default_str();
  cmd->add_option("--mark-mm", o->mark_mm, "mark size (mm; seen whole: its circumscribed disc)")
      ->check(CLI::Range(1.0, 200.0))
      ->capture_default_str();
  cmd->add_option("--reach-margin-mm", o->reach_margin_mm,
                  "a cell is reachable only if every cell centre this close is (mm)")
      ->check(CLI::Range(0.0, 50.0))
      ->capture_default_str();
  cmd->add_option("--head", o->heads,
                  "TILT,PAN,NOD (rad): see only from these head poses (repeatable; default: any "
                  "pose inside the head limits)");
  cmd->add_option("--png", o->png, "write the top-view picture here");
  cmd->add_option("--png-px-per-m", o->px_per_m, "the picture's scale (pixels per metre)")
      ->check(CLI::Range(200.0, 20000.0))
      ->capture_default_str();
  cmd->add_flag("--search", o->search, "search stances for the largest usable zone per paw");
  cmd->add_option("--top", o->top, "--search: how many stances to report")
      ->check(CLI::Range(1, 50))
      ->capture_default_str();
  cmd->add_option("--heights-mm", o->heights_mm, "--search: body heights (mm), comma-separated")
      ->delimiter(',');
  cmd->add_option("--pitches-rad", o->pitches_rad, "--search: nose-down pitches (rad)")
      ->delimiter(',');
  cmd->add_option("--front-x-mm", o->front_x_mm,
                  "--search: front contacts ahead of their J1 anchor (mm)")
      ->delimiter(',');
  cmd->add_option("--front-out-mm", o->front_out_mm,
                  "--search: front contacts outward of the zero pose's (mm)")
      ->delimiter(',');
  cmd->add_option("--hind-x-mm", o->hind_x_mm,
                  "--search: hind contacts behind the body origin (mm)")
      ->delimiter(',');
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(reach_zone, setup);
