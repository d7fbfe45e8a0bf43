// SPDX-License-Identifier: Apache-2.0
// One episode of a behaviour on the simulator, judged by the simulator's ground truth: load the
// config, optionally move the mark, tick until the behaviour finishes (or a time limit), and
// report the outcome, the chosen paw, the paw-to-mark distance, falls and timing. `pawprint run`
// runs one; `pawprint eval` runs many with different seeds, mark positions and world variants
// (evaluation.hpp).
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/image.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/sim/simulated_backend.hpp"

namespace pawprint::sim {

/// What an episode reports about the behaviour beyond its status and outcome: the paw it chose
/// and the target it located. The runner knows no behaviour's blackboard keys; the behaviour side
/// implements this (the reach skills: pawprint/skills/reach_report.hpp) and the caller passes it in
/// EpisodeOptions::probe.
class EpisodeProbe {
 public:
  virtual ~EpisodeProbe() = default;
  /// The paw the behaviour chose, if any (asked once, at the end of the episode).
  virtual std::optional<Leg> chosen_leg(const Behavior& behavior) const = 0;
  /// The target it located (body frame), if any (asked each time a state is left, until given).
  virtual std::optional<Eigen::Vector3d> located_target(const Behavior& behavior) const = 0;
};

struct EpisodeProgress {
  std::string state;  ///< current state of a state machine ("" for other behaviours)
  double time_s = 0.0;
  int detections = 0;                       ///< in this tick's frame (−1: no frame this tick)
  std::optional<Eigen::Vector3d> target_m;  ///< this tick's mapped target, body frame
};

/// A mark laid by the standing robot: its name in the world, where (world x, y) and its yaw.
struct LaidMark {
  std::string name;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
};

struct EpisodeOptions {
  double max_time_s = 60.0;  ///< simulated seconds before the episode is cut (outcome time_limit)
  /// Set: the episode runs in the world this returns instead of the config's (it is given the
  /// simulator built from the config, whose world() it may start from). The simulator is rebuilt
  /// in it before anything else (SimulatedBackend::rebuild_world).
  std::function<World(const Simulator& config_simulator)> world_variant;
  /// Place the world's first mark here (world frame) before the first tick.
  std::optional<Eigen::Vector2d> mark_position_m;
  double mark_yaw_rad = 0.0;
  /// Set: when the first state is left (the robot stands in its posture), the first mark is
  /// moved to the place this returns (world position, yaw) from the front paws' world (x, y),
  /// LF then RF. The eval lays its marks so: a person lays a mark by the robot as it stands,
  /// not where a planned stance would have put its paws (eval/sampling.hpp lay_in_stance).
  std::function<std::pair<Eigen::Vector2d, double>(const std::array<Eigen::Vector2d, 2>&)>
      lay_mark_in_stance;
  /// The same for other marks of the world, by name (the eval's second marks).
  std::function<std::vector<LaidMark>(const std::array<Eigen::Vector2d, 2>&)>
      lay_other_marks_in_stance;
  std::optional<std::uint64_t> seed;  ///< reset the simulator with this seed first
  /// Render pictures (head view with the detections drawn, third-person view) when each state is
  /// left and at the end. Costs ~50 ms each.
  bool snapshots = false;
  int third_width_px = 320;
  int third_height_px = 240;
  /// Called after every tick (progress lines).
  std::function<void(const EpisodeProgress&)> on_tick;
  /// Reads the chosen paw and the located target; null: the result has neither (nor the paw's
  /// distance to the mark or the locate error).
  std::shared_ptr<const EpisodeProbe> probe;
};

struct StateVisit {
  std::string name;
  double entered_s = 0.0;
  double left_s = 0.0;  ///< < 0 while current
  std::string outcome;  ///< behaviour status name at exit
};

struct Snapshot {
  std::string label;  ///< state name (or "end")
  double time_s = 0.0;
  Image head;   ///< head view with the detections drawn (rgb8)
  Image third;  ///< third-person view (rgb8)
};

struct EpisodeResult {
  bool finished = false;  ///< the behaviour finished (else the time limit cut it)
  BehaviorStatus status = BehaviorStatus::running;
  std::string outcome;  ///< the behaviour's outcome word, or "time_limit", "fault"
  std::string reason;
  std::optional<Leg> leg;                            ///< chosen paw (EpisodeOptions::probe), if any
  Eigen::Vector2d mark_m = Eigen::Vector2d::Zero();  ///< ground truth, world
  /// Where EpisodeOptions::lay_mark_in_stance laid it (position, yaw), if it did.
  std::optional<std::pair<Eigen::Vector2d, double>> mark_laid;
  std::vector<LaidMark> other_marks_laid;  ///< by EpisodeOptions::lay_other_marks_in_stance
  /// Horizontal distance from the chosen paw's contact point (ground truth) to the centre of the
  /// nearest mark of the world (its only one, or a second mark the behaviour chose instead).
  std::optional<double> paw_to_mark_m;
  std::string touched_mark;  ///< the name of that nearest mark ("" without a chosen paw)
  /// Where that point is at the end (world x, y): what the paw is on.
  std::optional<Eigen::Vector2d> paw_end_m;
  /// Located target (EpisodeOptions::probe) to the true centre of the mark nearest it
  /// (locate_error_m), with the body's pose when the state that located it was left: the
  /// perception error alone.
  std::optional<double> locate_error_m;
  /// Ground truth then: the front paws' (LF, RF) floor contacts, world x, y (where the zone's
  /// world offset, sampling.hpp zone_world_offset, can be checked against).
  std::optional<std::array<Eigen::Vector2d, 2>> front_paws_at_locate_m;
  /// Ground truth when the behaviour's first state was left (reach_mark: `initialise`, in the
  /// stance): the front paws' (LF, RF) floor contacts, world x, y. The eval judges zone marks
  /// against the stance as it was (sampling.hpp classify_in_stance).
  std::optional<std::array<Eigen::Vector2d, 2>> front_paws_in_stance_m;
  bool paw_in_contact = false;  ///< the chosen paw touches the floor at the end
  bool fell = false;            ///< fallen() was true at any tick
  /// The backend's clamp report: commanded joint targets outside the limits (joint × command).
  std::uint64_t clamped_targets = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  std::vector<StateVisit> states;
  std::vector<Snapshot> snapshots;
  std::vector<std::string> faults;
};

/// The perception error of a located target: the target (body frame at locate time) put in the
/// world with the body's pose then, to the mark's centre (world), horizontally. The located
/// point is on the floor under the mark's face; its height does not count.
double locate_error_m(const Pose& body_at_locate, const Eigen::Vector3d& target_body_m,
                      const Eigen::Vector2d& mark_world_m);

/// Runs one episode of `config_file` (its backend must be mujoco_sim). Throws ConfigError for a
/// bad config and std::invalid_argument if the backend is not the simulator or it has no mark.
EpisodeResult run_episode(const std::filesystem::path& config_file,
                          const EpisodeOptions& options = {});

}  // namespace pawprint::sim
