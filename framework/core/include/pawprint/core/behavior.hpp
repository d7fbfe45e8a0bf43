// SPDX-License-Identifier: Apache-2.0
// Behaviour stage: the top-level decision maker, ticked once per scheduler tick.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pawprint/core/detector.hpp"
#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/joint_command.hpp"
#include "pawprint/core/leg_solver.hpp"
#include "pawprint/core/mark_model.hpp"
#include "pawprint/core/plugin.hpp"
#include "pawprint/core/robot_backend.hpp"

namespace pawprint {

enum class BehaviorStatus { running, succeeded, failed };
std::string_view behavior_status_name(BehaviorStatus status);

/// This tick's perception results (computed by the scheduler before the behaviour is ticked).
struct Perception {
  const CameraFrame* frame = nullptr;  ///< the frame captured this tick, or null
  /// Of that frame, best first: the plausible ones (with a mark model, those the floor check
  /// kept; without one, all).
  std::vector<Detection> detections;
  std::vector<Detection> rejected;   ///< those the floor check rejected (floor.why says why)
  std::optional<FloorPoint> target;  ///< the best plausible detection's centre on the floor
};

/// Access to the configured stages, for behaviours that call them directly (e.g. a reach skill
/// asking a leg solver). Pointers are null for stages the config does not have.
class StageAccess {
 public:
  virtual ~StageAccess() = default;
  virtual Detector* detector() const = 0;
  virtual const FloorMapper* mapper() const = 0;
  /// The reach instance named `instance` in the config (e.g. "left_front"), or null.
  virtual const LegSolver* leg_solver(const std::string& instance) const = 0;
  virtual std::vector<std::string> leg_solver_names() const = 0;
  /// The config's mark model (its `mark:` section), or null if it has none.
  virtual const MarkModel* mark_model() const { return nullptr; }
};

class Blackboard;  // pawprint/core/blackboard.hpp

struct TickContext {
  std::uint64_t tick = 0;  ///< 0 for the first tick
  double time_s = 0.0;     ///< scheduler clock at the start of the tick
  double period_s = 0.0;
  const SensorSnapshot& sensors;
  const Perception& perception;
  JointCommandBuilder& command;  ///< write joint targets here (one producer per joint)
  const StageAccess& stages;
};

class Behavior : public Plugin {
 public:
  static constexpr const char* kStage = "behavior";
  /// Advances the behaviour by one tick. Returns running until it has finished. May throw; the
  /// scheduler turns that into a plugin fault and a failed behaviour.
  virtual BehaviorStatus tick(TickContext& context) = 0;
  /// Once finished: the outcome word ("succeeded", or e.g. "unreachable", "not_found") and a
  /// one-line reason, for reports. Empty while running or for behaviours without outcomes.
  virtual std::string outcome() const { return {}; }
  virtual std::string reason() const { return {}; }
  /// The values the behaviour's skills share (chosen paw, located mark...), for reports and
  /// tests; null for behaviours without one.
  virtual const Blackboard* blackboard() const { return nullptr; }
};

}  // namespace pawprint
