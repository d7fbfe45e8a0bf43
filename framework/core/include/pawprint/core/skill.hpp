// SPDX-License-Identifier: Apache-2.0
// Skill stage: one step of a behaviour (go to a posture, sweep the head, reach for the mark...).
// A state machine (the state_machine behaviour plugin) runs one skill per state. Skills are
// plugins like every other stage: a user adds one in their own .cpp (or an external library)
// with PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, MySkill, "my_skill") without touching framework/.
//
// Lifecycle inside a state machine: configure() once at load, with the parameters written in the
// state; activate() on entering the state; tick() once per scheduler tick while the state is
// current; deactivate() on leaving it, which also drops every connection the skill hold()s. A
// state entered again reuses the same instance: reset per-visit state in on_activate().
//
// Besides `static ParamSchema schema()` and `static const char* description()`, a skill class
// declares the blackboard keys it reads and writes: `static SkillPorts ports()` (blackboard.hpp).
// `pawprint schema SKILL` shows them, and loading a state machine checks that every key a state
// requires can be written by a state that runs before it.
#pragma once

#include <string>
#include <utility>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/blackboard.hpp"
#include "pawprint/core/errors.hpp"

namespace pawprint {

/// What a skill returns each tick. Transitions match on the status (`succeeded`, `failed`) or on
/// the exact outcome word.
struct SkillResult {
  BehaviorStatus status = BehaviorStatus::running;
  /// When finished: "succeeded", "failed", or a skill-specific word such as "unreachable" or
  /// "not_found" (snake_case; listed in the skill's description so YAML can match it).
  std::string outcome;
  std::string reason;  ///< one line for the log and the final report; may be empty

  static SkillResult running() { return {}; }
  static SkillResult succeeded(std::string reason = {}) {
    return {BehaviorStatus::succeeded, "succeeded", std::move(reason)};
  }
  static SkillResult failed(std::string outcome, std::string reason) {
    return {BehaviorStatus::failed, std::move(outcome), std::move(reason)};
  }
};

/// One tick as a skill sees it.
struct SkillTick {
  TickContext& tick;  ///< sensors, perception, joint command builder, stages
  Blackboard& blackboard;
  double time_in_state_s = 0.0;  ///< scheduler time since the state was entered
};

class Skill : public Plugin {
 public:
  static constexpr const char* kStage = "skill";
  /// Advances the skill by one tick. May throw; the state machine turns that into a plugin fault
  /// and the behaviour fails.
  virtual SkillResult tick(SkillTick& tick) = 0;
};

}  // namespace pawprint
