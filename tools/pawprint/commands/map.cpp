// SPDX-License-Identifier: Apache-2.0
// `pawprint map --config CONFIG U V --head TILT,PAN,NOD [--json]`: the floor point (metres, body
// frame) the config's mapping plugin gives for pixel (U, V) with the head at the given angles
// (radians) and the robot standing in its default posture (--posture for another), or the reason
// there is none.
// `pawprint locate --config CONFIG IMAGE --head TILT,PAN,NOD [--json]`: the config's detection
// stage on an image, as the scheduler runs it: the self-occlusion check, then, with a `mark:`
// model, the floor check of every detection (its size and shape on the floor, and why it was
// kept or rejected), then mapping of every detection's centre.
// Exit 2 for bad input or config, 1 when there is no floor point (map) or no plausible mark
// mapped (locate), 0 otherwise.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/runtime/floor_check.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/runtime/self_occlusion.hpp"
#include "pawprint/vision/image_io.hpp"

namespace {

using namespace pawprint;

struct Options {
  std::string config;
  std::vector<double> pixel;
  std::string image;
  std::vector<double> head;
  std::string posture;
  bool json = false;
};

struct Loaded {
  std::unique_ptr<Pipeline> pipeline;
  std::shared_ptr<const RobotModel> robot;
  JointVector joints{};
  ViewGeometry view;
};

Loaded load(const Options& o, SimClock& clock) {
  Loaded l;
  l.pipeline = cli::load_pipeline_or_exit(o.config, clock);
  if (l.pipeline->mapper() == nullptr) {
    throw cli::CommandExit{2, o.config + ": the config has no pipeline.mapping"};
  }
  l.robot = cli::robot_or_exit(*l.pipeline, o.config);
  l.joints = cli::posture_with_head(*l.robot, o.posture, o.head);
  l.view = view_geometry(*l.robot, l.joints, head_angles(l.joints));
  l.pipeline->activate();
  return l;
}

// "kept" (the whole mark), "plausible" (may be the mark, not judged whole) or "rejected".
std::string verdict(const FloorCheck& c) {
  return c.whole ? "kept" : c.plausible ? "plausible" : "rejected";
}

nlohmann::json to_json(const FloorPoint& f) {
  nlohmann::json j = {{"status", std::string(mapping_status_name(f.status))}};
  if (f.ok()) {
    j["point_m"] = {f.point_m.x(), f.point_m.y(), f.point_m.z()};
  } else {
    j["reason"] = f.reason;
  }
  return j;
}

std::string to_text(const FloorPoint& f) {
  if (f.ok()) {
    return fmt::format("floor point ({:.4f}, {:.4f}, {:.4f}) m", f.point_m.x(), f.point_m.y(),
                       f.point_m.z());
  }
  return fmt::format("no floor point: {} ({})", mapping_status_name(f.status), f.reason);
}

nlohmann::json to_json(const FloorCheck& c) {
  nlohmann::json j = {{"verdict", verdict(c)}, {"plausible", c.plausible},
                      {"whole", c.whole},      {"from_outline", c.from_outline},
                      {"area_m2", c.area_m2},  {"size_m", c.size_m}};
  if (c.from_outline) {
    j["elongation"] = c.elongation;
    j["corner_ratio"] = c.corner_ratio;
    j["centre_m"] = {c.centre_m.x(), c.centre_m.y(), c.centre_m.z()};
  }
  j["colored_pixels"] = c.colored_pixels;
  if (c.color_judged) j["hue_deg"] = c.hue_deg;
  if (!c.why.empty()) j["why"] = c.why;
  return j;
}

std::string to_text(const FloorCheck& c) {
  std::string out = fmt::format("floor check: {}, size {:.1f} mm", verdict(c), c.size_m * 1000.0);
  if (c.from_outline) {
    out += fmt::format(", elongation {:.2f}, corner ratio {:.3f}", c.elongation, c.corner_ratio);
  }
  if (c.color_judged) out += fmt::format(", hue {:.0f}°", c.hue_deg);
  if (!c.why.empty()) out += " (" + c.why + ")";
  return out;
}

void map(const Options& o) {
  SimClock clock;
  Loaded l = load(o, clock);
  const FloorPoint f = l.pipeline->mapper()->to_floor({o.pixel[0], o.pixel[1]}, l.view);
  if (o.json) {
    nlohmann::json j = to_json(f);
    j["pixel"] = {o.pixel[0], o.pixel[1]};
    cli::print_json(j);
  } else {
    std::cout << fmt::format("pixel ({}, {}): {}\n", o.pixel[0], o.pixel[1], to_text(f));
  }
  l.pipeline->deactivate();
  if (!f.ok()) throw cli::CommandExit{1, ""};
}

void locate(const Options& o) {
  SimClock clock;
  Loaded l = load(o, clock);
  Detector* detector = l.pipeline->detector();
  if (detector == nullptr) {
    throw cli::CommandExit{2, o.config + ": the config has no pipeline.detection"};
  }
  CameraFrame frame;
  try {
    frame = vision::read_frame(o.image);
  } catch (const vision::ImageIoError& e) {
    throw cli::CommandExit{1, e.what()};
  }
  frame.head = l.view.head;
  std::vector<Detection> found = detect_with_self_occlusion(*detector, frame, *l.robot, l.joints);
  const MarkModel* mark = l.pipeline->mark_model();
  if (mark != nullptr) {
    // With the scheduler's fallback where the mapper does not map (a table away from its pose).
    const CameraModelMapper camera_model(l.robot->camera().intrinsics());
    for (Detection& d : found) {
      check_on_floor(d, frame.image, *l.pipeline->mapper(), l.view, *mark, &camera_model);
    }
  }
  nlohmann::json list = nlohmann::json::array();
  bool any = false;
  if (!o.json) {
    std::cout << o.image << ": " << found.size() << " detection(s)"
              << (mark != nullptr ? "" : " (the config has no mark: model, so no floor check)")
              << "\n";
  }
  for (std::size_t i = 0; i < found.size(); ++i) {
    const Detection& d = found[i];
    const FloorPoint f = l.pipeline->mapper()->to_floor(d.centre_px, l.view);
    any = any || (f.ok() && d.floor.plausible);
    if (o.json) {
      nlohmann::json j = to_json(f);
      j["centre_px"] = {d.centre_px.x(), d.centre_px.y()};
      j["confidence"] = d.confidence;
      j["pixel_count"] = d.pixel_count;
      j["partly_hidden"] = d.partly_hidden;
      if (d.partly_hidden) j["hidden_by"] = d.hidden_by;
      if (d.floor.checked) j["floor_check"] = to_json(d.floor);
      list.push_back(j);
    } else {
      std::cout << fmt::format("  #{} centre ({:.2f}, {:.2f}) px: {}\n", i + 1, d.centre_px.x(),
                               d.centre_px.y(), to_text(f));
      if (d.floor.checked) std::cout << "     " << to_text(d.floor) << "\n";
    }
  }
  if (o.json) cli::print_json({{"image", o.image}, {"marks", list}});
  l.pipeline->deactivate();
  if (!any) throw cli::CommandExit{1, ""};
}

void add_common(CLI::App* cmd, Options& o) {
  cmd->add_option("--config", o.config, "Config with pipeline.mapping (and robot.description)")
      ->required()
      ->check(CLI::ExistingFile);
  pawprint::cli::add_head_option(*cmd, o.head);
  cmd->add_option("--posture", o.posture, "Posture of the description (default: its default)");
  cmd->add_flag("--json", o.json, "machine-readable output");
}

void setup_map(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("map", "Map a pixel to the floor with the config's mapper");
  add_common(cmd, *o);
  cmd->add_option("pixel", o->pixel, "U V (pixels, u right, v down)")->required()->expected(2);
  cmd->callback([o] { map(*o); });
}

void setup_locate(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("locate", "Detect marks in an image and map them to the floor");
  add_common(cmd, *o);
  cmd->add_option("image", o->image, "PNG/JPEG or .pawframe image")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->callback([o] { locate(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(map, setup_map);
PAWPRINT_CLI_COMMAND(locate, setup_locate);
