// SPDX-License-Identifier: Apache-2.0
// Events: one typed Boost.Signals2 signal per topic. Data flows through return values; signals are
// for observation (logs, recorders, tests, UIs) and for state-machine triggers. Everything is
// emitted on the scheduler thread. Plugins keep their connections with Plugin::hold(), so they are
// dropped on deactivate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <boost/signals2/signal.hpp>

#include "pawprint/core/behavior.hpp"

namespace pawprint {

struct Fault {
  std::string stage;     ///< "detection", "behavior", ...
  std::string instance;  ///< config location, e.g. "pipeline.detection"
  std::string plugin;    ///< registered name
  std::string what;      ///< the exception text
};

struct TickStats {
  std::uint64_t tick = 0;
  double time_s = 0.0;      ///< scheduler time at the start of the tick
  double duration_s = 0.0;  ///< wall time spent in the tick (not deterministic)
  bool overrun = false;     ///< duration exceeded the period
};

class EventBus {
 public:
  template <typename... Args>
  using Signal = boost::signals2::signal<void(Args...)>;

  Signal<const SensorSnapshot&> sensors_updated;
  Signal<const CameraFrame&> frame_captured;
  Signal<const std::vector<Detection>&, const CameraFrame&> marks_detected;
  Signal<const Detection&> mark_seen;  ///< first frame with a mark after frames without one
  Signal<> mark_lost;                  ///< after the configured number of frames without a mark
  Signal<const FloorPoint&, const Detection&> target_mapped;
  Signal<const std::string&> state_entered;
  Signal<const std::string&, BehaviorStatus> state_exited;  ///< state, the skill's outcome
  Signal<const JointCommand&> joint_command_sent;
  Signal<const Fault&> plugin_fault;
  Signal<BehaviorStatus> behavior_finished;
  Signal<const TickStats&> tick_completed;
};

}  // namespace pawprint
