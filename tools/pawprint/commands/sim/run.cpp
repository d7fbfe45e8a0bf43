// SPDX-License-Identifier: Apache-2.0
// `pawprint run CONFIG [--out DIR] [--max-time-s S] [--mark-m X,Y [--mark-yaw-deg D]] [--seed N]
// [--json]`: runs the configured behaviour on the simulator (backend mujoco_sim) until it finishes
// or the time limit, with a live progress line on stderr, then prints the result judged by the
// simulator's ground truth and writes DIR/contact_sheet.png (per state: the head view with the
// detections drawn and a third-person view, taken when the state was left; last row: the end). Exit
// 0 if the behaviour succeeded without falling, 1 otherwise, 2 for a bad config.
#include <unistd.h>
#include <cmath>

#include <cstdio>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "command.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/sim/episode.hpp"
#include "pawprint/skills/reach_report.hpp"
#include "pawprint/vision/cv_view.hpp"
#include "pawprint/vision/image_io.hpp"

namespace {

using pawprint::sim::EpisodeResult;

struct Options {
  std::string config;
  std::string out = "out";
  double max_time_s = 60.0;
  std::vector<double> mark_m;
  double mark_yaw_deg = 0.0;
  std::int64_t seed = -1;
  bool json = false;
  bool quiet = false;
};

/// One row per snapshot: label | head view (detections drawn) | third-person view.
cv::Mat contact_sheet(const EpisodeResult& r) {
  std::vector<cv::Mat> rows;
  for (const auto& s : r.snapshots) {
    cv::Mat head = pawprint::vision::to_bgr(s.head);
    cv::Mat third = pawprint::vision::to_bgr(s.third);
    const int h = std::max(head.rows, third.rows);
    cv::Mat row(h + 28, head.cols + 4 + third.cols, CV_8UC3, cv::Scalar(40, 40, 40));
    head.copyTo(row(cv::Rect(0, 28, head.cols, head.rows)));
    third.copyTo(row(cv::Rect(head.cols + 4, 28, third.cols, third.rows)));
    char label[128];
    std::snprintf(label, sizeof label, "%s  (t = %.2f s)", s.label.c_str(), s.time_s);
    cv::putText(row, label, {6, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
    rows.push_back(row);
  }
  if (rows.empty()) return {};
  int width = 0;
  for (const auto& m : rows) width = std::max(width, m.cols);
  for (auto& m : rows) {
    if (m.cols < width)
      cv::copyMakeBorder(m, m, 0, 0, 0, width - m.cols, cv::BORDER_CONSTANT, {40, 40, 40});
  }
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  return sheet;
}

nlohmann::json to_json(const EpisodeResult& r) {
  nlohmann::json j;
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["finished"] = r.finished;
  j["paw"] = r.leg ? nlohmann::json(std::string(pawprint::leg_name(*r.leg))) : nlohmann::json();
  j["paw_to_mark_m"] = r.paw_to_mark_m ? nlohmann::json(*r.paw_to_mark_m) : nullptr;
  j["touched_mark"] = r.touched_mark.empty() ? nlohmann::json() : nlohmann::json(r.touched_mark);
  j["paw_in_contact"] = r.paw_in_contact;
  j["mark_m"] = {r.mark_m.x(), r.mark_m.y()};
  j["fell"] = r.fell;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["faults"] = r.faults;
  for (const auto& s : r.states) {
    j["states"].push_back({{"name", s.name},
                           {"entered_s", s.entered_s},
                           {"left_s", s.left_s},
                           {"outcome", s.outcome}});
  }
  return j;
}

void run(const Options& o) {
  pawprint::sim::EpisodeOptions e;
  e.probe = pawprint::skills::reach_report();
  e.max_time_s = o.max_time_s;
  e.snapshots = !o.out.empty();
  if (!o.mark_m.empty()) {
    if (o.mark_m.size() != 2) throw pawprint::cli::CommandExit{2, "--mark-m needs X,Y (metres)"};
    e.mark_position_m = Eigen::Vector2d(o.mark_m[0], o.mark_m[1]);
    e.mark_yaw_rad = o.mark_yaw_deg * M_PI / 180.0;
  } else if (o.mark_yaw_deg != 0.0) {
    throw pawprint::cli::CommandExit{2, "--mark-yaw-deg needs --mark-m (it turns the placed mark)"};
  }
  if (o.seed >= 0) e.seed = static_cast<std::uint64_t>(o.seed);
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (!o.quiet) {
    e.on_tick = [tty, last = -1.0](const pawprint::sim::EpisodeProgress& p) mutable {
      // A line per 0.5 s of simulated time; on a terminal it overwrites itself.
      if (p.time_s - last < 0.5) return;
      last = p.time_s;
      char sees[96] = "no frame";
      if (p.detections >= 0) {
        if (p.target_m) {
          std::snprintf(sees, sizeof sees, "%d mark(s), target (%.3f, %.3f) m", p.detections,
                        p.target_m->x(), p.target_m->y());
        } else {
          std::snprintf(sees, sizeof sees, "%d mark(s)", p.detections);
        }
      }
      std::fprintf(stderr, "%s%-14s t = %6.2f s  sees: %-40s%s", tty ? "\r" : "", p.state.c_str(),
                   p.time_s, sees, tty ? "" : "\n");
    };
  }
  EpisodeResult r;
  try {
    r = pawprint::sim::run_episode(o.config, e);
  } catch (const pawprint::ConfigError& err) {
    throw pawprint::cli::CommandExit{2, err.what()};
  } catch (const std::invalid_argument& err) {
    throw pawprint::cli::CommandExit{2, err.what()};
  }
  if (!o.quiet && tty) std::fprintf(stderr, "\n");

  std::string sheet_file;
  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    const cv::Mat sheet = contact_sheet(r);
    if (!sheet.empty()) {
      sheet_file = (std::filesystem::path(o.out) / "contact_sheet.png").string();
      pawprint::vision::write_image(sheet_file, pawprint::vision::image_from_bgr(sheet));
    }
  }
  const bool ok = r.outcome == "succeeded" && !r.fell;
  if (o.json) {
    nlohmann::json j = to_json(r);
    j["ok"] = ok;
    if (!sheet_file.empty()) j["contact_sheet"] = sheet_file;
    pawprint::cli::print_json(j);
  } else {
    std::cout << "outcome:      " << r.outcome << (r.reason.empty() ? "" : " — " + r.reason)
              << "\n";
    std::cout << "paw:          " << (r.leg ? std::string(pawprint::leg_name(*r.leg)) : "none")
              << "\n";
    char line[160];
    if (r.paw_to_mark_m) {
      // The nearest mark's name (the world may have more than one).
      std::snprintf(line, sizeof line, "paw to mark:  %.1f mm (ground truth, mark '%s'%s)\n",
                    *r.paw_to_mark_m * 1e3, r.touched_mark.c_str(),
                    r.paw_in_contact ? "" : "; paw NOT on the floor");
      std::cout << line;
    }
    std::snprintf(line, sizeof line, "time:         %.2f s simulated, %.2f s wall\n", r.sim_time_s,
                  r.wall_time_s);
    std::cout << line << "fell:         " << (r.fell ? "yes" : "no") << "\n";
    for (const auto& s : r.states) {
      std::snprintf(line, sizeof line, "  %-14s %6.2f .. %6.2f s  %s\n", s.name.c_str(),
                    s.entered_s, s.left_s, s.outcome.c_str());
      std::cout << line;
    }
    if (!sheet_file.empty()) std::cout << "contact sheet: " << sheet_file << "\n";
  }
  if (!ok) throw pawprint::cli::CommandExit{1, ""};
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a behaviour on the simulator to the end; print the result, write pictures");
  cmd->add_option("config", o->config, "Config (backend mujoco_sim), e.g. configs/reach_mark.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Folder for contact_sheet.png (empty: no pictures)");
  cmd->add_option("--max-time-s", o->max_time_s, "Simulated seconds before giving up");
  cmd->add_option("--mark-m", o->mark_m, "Place the world's first mark at X,Y (world, metres)")
      ->delimiter(',');
  cmd->add_option("--mark-yaw-deg", o->mark_yaw_deg,
                  "Turn the placed mark by this yaw (degrees, about the vertical; with --mark-m)")
      ->check(CLI::Range(-360.0, 360.0));
  cmd->add_option("--seed", o->seed, "Reset the simulator with this seed");
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  cmd->add_flag("--quiet", o->quiet, "No progress line");
  cmd->callback([o] {
    try {
      run(*o);
    } catch (const pawprint::BackendError& e) {
      throw pawprint::cli::CommandExit{1, e.what()};
    }
  });
}

}  // namespace

PAWPRINT_CLI_COMMAND(run, setup);
