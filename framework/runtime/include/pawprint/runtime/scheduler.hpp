// SPDX-License-Identifier: Apache-2.0
// The scheduler ticks a pipeline at a fixed period. One tick:
//   1. backend.read()                           → sensors_updated
//   2. backend.grab_frame(); if a frame came:   → frame_captured
//        detector.detect(frame)                 → marks_detected, mark_seen / mark_lost
//        mapper.to_floor(best detection)        → target_mapped   (needs a view geometry)
//   3. behavior.tick(context)                   (writes joint targets into the command builder;
//                                                two producers for one joint is a fault)
//   4. backend.write(command)                   → joint_command_sent
//   5. backend.advance_to(t + period); clock.sleep_until(t + period)
//   6.                                          → tick_completed
// A stage that throws becomes a plugin_fault event and a failed behaviour; the scheduler stops
// ticking (status() == failed) instead of crashing.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "pawprint/core/clock.hpp"
#include "pawprint/runtime/pipeline.hpp"

namespace pawprint {

class Scheduler {
 public:
  /// Computes the view geometry (camera pose, floor plane) for mapping from the sensors and the
  /// frame's head angles. Set by default from the pipeline's robot description (kinematics);
  /// without one, the mapping stage is skipped.
  using ViewGeometryFn =
      std::function<std::optional<ViewGeometry>(const SensorSnapshot&, const CameraFrame&)>;

  /// `pipeline` must have a backend and a behaviour, and be activated by the caller or by the
  /// first tick. Both references must outlive the scheduler.
  Scheduler(Pipeline& pipeline, Clock& clock);

  void set_view_geometry(ViewGeometryFn fn) { view_geometry_ = std::move(fn); }

  /// Runs one tick. Returns the behaviour's status after it.
  BehaviorStatus tick();
  /// Runs `ticks` ticks or until the behaviour finishes, whichever is first.
  BehaviorStatus run_for(std::uint64_t ticks);
  /// Runs until `done()` is true after a tick, the behaviour finishes, or `max_ticks` ticks ran.
  BehaviorStatus run_until(const std::function<bool()>& done, std::uint64_t max_ticks);

  BehaviorStatus status() const { return status_; }
  std::uint64_t ticks() const { return tick_; }
  double time_s() const { return clock_.now_s(); }
  const Perception& last_perception() const { return perception_; }

 private:
  void fault(const StageInstance& where, const std::string& what);
  const StageInstance& instance_of(const std::string& stage) const;

  Pipeline& pipeline_;
  Clock& clock_;
  ViewGeometryFn view_geometry_;
  std::unique_ptr<FloorMapper> camera_model_;  ///< the floor check's fallback (floor_check.hpp)
  std::vector<StageInstance> instances_;
  BehaviorStatus status_ = BehaviorStatus::running;
  std::uint64_t tick_ = 0;
  Perception perception_;
  std::optional<CameraFrame> frame_;
  int frames_without_mark_ = 0;
  bool mark_visible_ = false;
};

}  // namespace pawprint
