// SPDX-License-Identifier: Apache-2.0
// `pawprint detect --config CONFIG IMAGE... [--json] [--overlay OUT.png] [--mask OUT.png]`:
// runs the config's detection stage on still images (PNG/JPEG, or raw .pawframe frames) and
// prints what it finds. --overlay writes the image with the detections drawn, --mask the pixels
// the detector accepted (for tuning thresholds by eye). With several images, OUT.png becomes
// OUT_<image file name, dots as underscores>.png (a.png → OUT_a_png.png). Exit 2 for a config error
// (every diagnostic printed), 1 when an image cannot be read (or an output written), 0 otherwise,
// marks found or not.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/vision/image_io.hpp"
#include "pawprint/vision/overlay.hpp"

namespace {

namespace fs = std::filesystem;

struct Options {
  std::string config;
  std::vector<std::string> images;
  bool json = false;
  std::string overlay;
  std::string mask;
  int overlay_scale = 3;
};

// OUT.png for one image; OUT_<file name of the image, '.' → '_'>.png for several.
fs::path output_for(const std::string& out, const std::string& image, bool several) {
  if (!several) return out;
  const fs::path o(out);
  std::string name = fs::path(image).filename().string();
  for (char& c : name) c = c == '.' ? '_' : c;
  return o.parent_path() / (o.stem().string() + "_" + name + o.extension().string());
}

nlohmann::json to_json(const pawprint::Detection& d) {
  return {{"centre_px", {d.centre_px.x(), d.centre_px.y()}},
          {"box",
           {{"u_min", d.box.u_min},
            {"v_min", d.box.v_min},
            {"u_max", d.box.u_max},
            {"v_max", d.box.v_max}}},
          {"pixel_count", d.pixel_count},
          {"score", d.score},
          {"confidence", d.confidence},
          {"shape", d.shape}};
}

void run(const Options& o) {
  using namespace pawprint;
  SimClock clock;
  std::unique_ptr<Pipeline> pipeline = cli::load_pipeline_or_exit(o.config, clock);
  Detector* detector = pipeline->detector();
  if (detector == nullptr) {
    throw cli::CommandExit{2, o.config + ": the config has no pipeline.detection"};
  }
  std::string plugin;
  for (const StageInstance& s : pipeline->instances()) {
    if (s.stage == Detector::kStage) plugin = s.plugin;
  }
  pipeline->activate();

  const bool several = o.images.size() > 1;
  bool failed = false;
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& path : o.images) {
    CameraFrame frame;
    try {
      frame = vision::read_frame(path);
    } catch (const vision::ImageIoError& e) {
      std::cerr << "pawprint detect: " << e.what() << "\n";
      failed = true;
      continue;
    }
    Image mask;
    std::vector<Detection> found;
    try {
      found = detector->detect(frame, o.mask.empty() ? nullptr : &mask);
    } catch (const PluginError& e) {
      std::cerr << "pawprint detect: " << path << ": " << e.what() << "\n";
      failed = true;
      continue;
    }
    try {
      if (!o.overlay.empty()) {
        vision::write_image(output_for(o.overlay, path, several),
                            vision::draw_detections(frame.image, found, o.overlay_scale));
      }
      if (!o.mask.empty()) vision::write_image(output_for(o.mask, path, several), mask);
    } catch (const vision::ImageIoError& e) {
      std::cerr << "pawprint detect: " << e.what() << "\n";
      failed = true;
    }
    if (o.json) {
      nlohmann::json list = nlohmann::json::array();
      for (const Detection& d : found) list.push_back(to_json(d));
      out.push_back({{"image", path},
                     {"width", frame.image.width},
                     {"height", frame.image.height},
                     {"format", std::string(pawprint::pixel_format_name(frame.image.format))},
                     {"detector", plugin},
                     {"detections", list}});
      continue;
    }
    std::cout << fmt::format("{} ({}x{} {}, {}): ", path, frame.image.width, frame.image.height,
                             std::string(pawprint::pixel_format_name(frame.image.format)), plugin);
    if (found.empty()) {
      std::cout << "no mark\n";
      continue;
    }
    std::cout << found.size() << (found.size() == 1 ? " mark\n" : " marks\n");
    for (std::size_t i = 0; i < found.size(); ++i) {
      const Detection& d = found[i];
      std::cout << fmt::format(
          "  #{} centre ({:.2f}, {:.2f}) px  box u {}..{} v {}..{}  pixels {}  score {:.4g}  "
          "confidence {:.3f}{}\n",
          i + 1, d.centre_px.x(), d.centre_px.y(), d.box.u_min, d.box.u_max, d.box.v_min,
          d.box.v_max, d.pixel_count, d.score, d.confidence, d.shape.empty() ? "" : "  " + d.shape);
    }
  }
  if (o.json) cli::print_json(out);
  pipeline->deactivate();
  if (failed) throw cli::CommandExit{1, ""};
}

void setup_detect(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Run a config's detection stage on PNG/JPEG images or raw .pawframe frames");
  cmd->add_option("--config", options->config, "Config with a pipeline.detection section")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("images", options->images, "Images (PNG, JPEG, .pawframe)")->required();
  cmd->add_flag("--json", options->json, "Machine-readable output");
  cmd->add_option("--overlay", options->overlay,
                  "Write the image with the detections drawn (OUT_<image>_<ext>.png for several)");
  cmd->add_option("--mask", options->mask,
                  "Write the detector's accepted pixels, white on black (OUT_<image>_<ext>.png "
                  "for several)");
  cmd->add_option("--overlay-scale", options->overlay_scale, "Enlarge the overlay (default 3)")
      ->check(CLI::Range(1, 16));
  cmd->callback([options] { run(*options); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(detect, setup_detect);
