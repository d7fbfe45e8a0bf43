// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "pawprint/core/events.hpp"
#include "pawprint/core/skill.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/scheduler.hpp"
#include "pawprint/vision/overlay.hpp"

namespace pawprint::sim {

namespace {

Snapshot take_snapshot(Simulator& sim, Detector* detector, const std::string& label,
                       const EpisodeOptions& o) {
  Snapshot s;
  s.label = label;
  s.time_s = sim.time_s();
  const Image head = sim.render_head();
  std::vector<Detection> found;
  if (detector != nullptr) {
    CameraFrame frame;
    frame.image = head;
    frame.timestamp_s = s.time_s;
    found = detector->detect(frame, nullptr);
  }
  s.head = vision::draw_detections(head, found, 2);
  // The offscreen buffer bounds the third-person size (backend param third_person_px).
  const int max_w = std::max(sim.options().third_width_px, sim.robot().camera().width_px);
  const int max_h = std::max(sim.options().third_height_px, sim.robot().camera().height_px);
  s.third = sim.render_third_person(std::min(o.third_width_px, max_w),
                                    std::min(o.third_height_px, max_h), 65.0, -35.0, 0.5);
  return s;
}

/// The mark of `marks` (not empty) nearest by `distance`, and that distance.
template <class Distance>
std::pair<std::string, double> nearest_mark(const std::vector<std::string>& marks,
                                            Distance distance) {
  std::pair<std::string, double> best{marks.front(), distance(marks.front())};
  for (const std::string& m : marks) {
    const double d = distance(m);
    if (d < best.second) best = {m, d};
  }
  return best;
}

}  // namespace

double locate_error_m(const Pose& body, const Eigen::Vector3d& target_body_m,
                      const Eigen::Vector2d& mark_world_m) {
  const Eigen::Vector3d world = body.position_m + body.rotation * target_body_m;
  return (world.head<2>() - mark_world_m).norm();
}

EpisodeResult run_episode(const std::filesystem::path& config_file, const EpisodeOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  SimClock clock;
  auto pipeline = load_pipeline(config_file, clock);
  Simulator* sim = simulator_of(*pipeline);
  if (sim == nullptr) {
    throw std::invalid_argument(
        config_file.string() +
        ": the episode needs the simulator: backend: { plugin: mujoco_sim }");
  }
  if (o.world_variant) {
    SimulatedBackend* backend = simulated_backend_of(*pipeline);
    backend->rebuild_world(o.world_variant(*sim));
    sim = &backend->simulator();
  }
  const auto marks = sim->mark_names();
  if (marks.empty()) {
    throw std::invalid_argument(config_file.string() + ": the simulator world has no mark");
  }
  if (o.seed) sim->reset(*o.seed);
  if (o.mark_position_m) sim->place_mark(marks.front(), *o.mark_position_m, o.mark_yaw_rad);

  EpisodeResult r;
  std::string current;
  EventBus& events = pipeline->events();
  // Connections are scoped: they go before the pipeline does.
  boost::signals2::scoped_connection entered =
      events.state_entered.connect([&](const std::string& name) {
        current = name;
        r.states.push_back({name, clock.now_s(), -1.0, ""});
      });
  boost::signals2::scoped_connection exited =
      events.state_exited.connect([&](const std::string& name, BehaviorStatus status) {
        for (auto it = r.states.rbegin(); it != r.states.rend(); ++it) {
          if (it->name == name && it->left_s < 0.0) {
            it->left_s = clock.now_s();
            it->outcome = std::string(behavior_status_name(status));
            break;
          }
        }
        const auto front_paws = [&] {
          const auto paws = sim->paw_truth();
          std::array<Eigen::Vector2d, 2> front;
          for (std::size_t k = 0; k < 2; ++k)
            front[k] = paws[k].in_contact ? Eigen::Vector2d(paws[k].contact_m.head<2>())
                                          : Eigen::Vector2d(paws[k].ball_centre_m.head<2>());
          return front;
        };
        if (!r.front_paws_in_stance_m) {
          r.front_paws_in_stance_m = front_paws();
          if (o.lay_mark_in_stance) {
            r.mark_laid = o.lay_mark_in_stance(*r.front_paws_in_stance_m);
            sim->place_mark(marks.front(), r.mark_laid->first, r.mark_laid->second);
          }
          if (o.lay_other_marks_in_stance) {
            r.other_marks_laid = o.lay_other_marks_in_stance(*r.front_paws_in_stance_m);
            for (const LaidMark& m : r.other_marks_laid)
              sim->place_mark(m.name, m.position_m, m.yaw_rad);
          }
        }
        if (!r.locate_error_m && o.probe) {
          // The target first appears when the state that located it is left: the body's pose
          // now is the one it was located with.
          if (const auto target = o.probe->located_target(*pipeline->behavior())) {
            // To the mark nearest the located point: with two marks the paw may go to either.
            r.locate_error_m =
                nearest_mark(marks, [&](const std::string& m) {
                  return locate_error_m(sim->body_pose(), *target, sim->mark(m).position_m);
                }).second;
            r.front_paws_at_locate_m = front_paws();
          }
        }
        if (o.snapshots) r.snapshots.push_back(take_snapshot(*sim, pipeline->detector(), name, o));
      });
  boost::signals2::scoped_connection faults = events.plugin_fault.connect(
      [&](const Fault& f) { r.faults.push_back(f.instance + " (" + f.plugin + "): " + f.what); });

  pipeline->activate();
  Scheduler scheduler(*pipeline, clock);
  const double period = pipeline->scheduler().period_s;
  const auto max_ticks = static_cast<std::uint64_t>(std::ceil(o.max_time_s / period));
  for (std::uint64_t i = 0; i < max_ticks && scheduler.status() == BehaviorStatus::running; ++i) {
    scheduler.tick();
    r.fell = r.fell || sim->fallen();
    if (o.on_tick) {
      const Perception& p = scheduler.last_perception();
      EpisodeProgress progress{current, clock.now_s(),
                               p.frame ? static_cast<int>(p.detections.size()) : -1, std::nullopt};
      if (p.target && p.target->ok()) progress.target_m = p.target->point_m;
      o.on_tick(progress);
    }
  }

  r.status = scheduler.status();
  r.finished = r.status != BehaviorStatus::running;
  const Behavior& behavior = *pipeline->behavior();
  r.outcome = behavior.outcome();
  r.reason = behavior.reason();
  if (!r.faults.empty()) {
    r.outcome = "fault";
    r.reason = r.faults.front();
  } else if (!r.finished) {
    r.outcome = "time_limit";
    r.reason = "still running after " + std::to_string(o.max_time_s) + " s";
  } else if (r.outcome.empty()) {
    r.outcome = std::string(behavior_status_name(r.status));
  }
  if (o.probe) r.leg = o.probe->chosen_leg(behavior);
  r.mark_m = sim->mark(marks.front()).position_m;
  if (r.leg) {
    const PawTruth paw = sim->paw_truth()[static_cast<std::size_t>(*r.leg)];
    r.paw_in_contact = paw.in_contact;
    // Without contact, the point of the ball straight below its centre.
    const Eigen::Vector3d point =
        paw.in_contact ? paw.contact_m
                       : Eigen::Vector3d(paw.ball_centre_m -
                                         sim->robot().ball_radius_m() * Eigen::Vector3d::UnitZ());
    // To the nearest mark (the world's first unless there are more): a paw on any mark is on
    // a mark; touched_mark says which.
    std::tie(r.touched_mark, r.paw_to_mark_m) = nearest_mark(marks, [&](const std::string& m) {
      return (point.head<2>() - sim->mark(m).position_m).norm();
    });
    r.paw_end_m = point.head<2>();
  }
  r.fell = r.fell || sim->fallen();
  for (const std::uint64_t n : sim->clamp_counts()) r.clamped_targets += n;
  r.sim_time_s = clock.now_s();
  if (o.snapshots) r.snapshots.push_back(take_snapshot(*sim, pipeline->detector(), "end", o));
  pipeline->deactivate();
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace pawprint::sim
