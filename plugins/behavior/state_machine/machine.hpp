// SPDX-License-Identifier: Apache-2.0
// The running state machine, shared by the `state_machine` behaviour and the `state_machine`
// skill (a machine nested in a state of another). Semantics: docs/behaviors.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <boost/signals2/connection.hpp>

#include "pawprint/core/skill.hpp"
#include "pawprint/state_machine/definition.hpp"

namespace pawprint::state_machine {

class Machine {
 public:
  /// Creates and configures one skill per state. `owner` is the context of the plugin that runs
  /// the machine; `state_prefix` is prepended to state names in events and logs ("reach/" for
  /// a machine nested in state `reach`). Throws what a skill's configure throws.
  Machine(Definition definition, const PluginContext& owner, std::string state_prefix);
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  /// Back to the start (the initial state is entered on the next tick). Returns the connections
  /// to the trigger events, for the owner to hold() until it is deactivated.
  std::vector<boost::signals2::connection> start();
  /// Advances the current state's skill by one tick and fires the first matching transition.
  /// Returns running until the machine has finished; then its final result, every tick.
  /// A skill that throws is rethrown as a PluginError naming the state.
  SkillResult tick(TickContext& context, Blackboard& blackboard);
  /// Leaves the current state, if any (the owner is being deactivated).
  void stop();

  bool finished() const { return result_.status != BehaviorStatus::running; }
  const SkillResult& result() const { return result_; }
  /// The current state's name (with the prefix), or "" before the first tick and once finished.
  std::string current_state() const;
  const Definition& definition() const { return definition_; }

 private:
  /// Enters state `index`, or, if it has used its max_visits, follows its after_max_visits
  /// (again for every used-up state on the way; a cycle of them finishes with `no_transition`).
  /// `last_reason` is the reason of the transition that led here ("" for the initial state).
  /// Returns false if the machine finished instead.
  bool go_to(int index, const std::string& last_reason, double time_s);
  void enter(int index, double time_s);
  /// `why`: the skill's outcome and reason when it finished (logged with the exit; "": none).
  void leave(BehaviorStatus status, double time_s, const std::string& why = {});
  void finish(SkillResult result, double time_s);

  Definition definition_;
  PluginContext owner_;
  std::string prefix_;
  std::vector<std::unique_ptr<Skill>> skills_;  // one per state, same order
  std::vector<std::int64_t> visits_;            // per state: times entered since start()
  int current_ = -1;
  bool started_ = false;
  double entered_at_s_ = 0.0;
  double last_time_s_ = 0.0;
  std::vector<std::string> pending_events_;  // arrived since the last tick, in order
  SkillResult result_;
};

}  // namespace pawprint::state_machine
