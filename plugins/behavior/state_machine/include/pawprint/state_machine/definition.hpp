// SPDX-License-Identifier: Apache-2.0
// A state machine's definition (behaviors/*.yaml), read and checked at load time. Format and
// semantics: docs/behaviors.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pawprint/core/blackboard.hpp"
#include "pawprint/core/params.hpp"
#include "pawprint/core/settings_schema.hpp"

namespace pawprint::state_machine {

/// What makes a transition fire.
enum class Trigger {
  succeeded,  ///< on: succeeded  (the skill finished with status succeeded)
  failed,     ///< on: failed     (any failed outcome)
  timeout,    ///< on: timeout    (the state's timeout_s passed)
  outcome,    ///< on: WORD       (the skill finished with exactly this outcome word)
  event,      ///< event: NAME    (the EventBus signal arrived since the last tick)
};

/// Where the machine goes: `to:` a state or `finish:` with an outcome word (exactly one is set).
struct Destination {
  std::string to;      ///< the next state; empty when the machine finishes
  std::string finish;  ///< the outcome word the machine finishes with; empty with `to`
};

struct Transition {
  Trigger trigger = Trigger::succeeded;
  std::string word;  ///< the outcome word (Trigger::outcome) or the event name (Trigger::event)
  Destination next;
};

struct State {
  std::string name;
  std::string skill;  ///< a registered skill plugin
  ParamSet params;    ///< validated against the skill's schema
  std::optional<double> timeout_s;
  std::vector<Transition> transitions;  ///< in declaration order: the first match fires
  /// How often the state may be entered per run of the machine; entering it once more follows
  /// after_max_visits instead (bounds loops such as search <-> locate).
  std::optional<std::int64_t> max_visits;
  Destination after_max_visits;  ///< set iff max_visits is
  /// The blackboard keys the state's skill reads and writes: the skill's static ports(), or for a
  /// nested machine its Definition::ports().
  SkillPorts ports;
};

struct Definition {
  std::string file;  ///< as given to load_definition (diagnostics name it)
  std::string description;
  std::string initial;
  std::vector<State> states;

  /// The index of the state named `name`, or -1.
  int index_of(const std::string& name) const;
  /// Every word a `finish:` of this machine (in a transition or an after_max_visits) can produce
  /// (for checking a parent's `on:`).
  std::vector<std::string> finish_words() const;
  /// The ports of this machine run as one state of another (it shares the parent's blackboard):
  /// every key a state reachable from `initial` writes (may_write), and every key such a state
  /// reads that no state of this machine which can run before it writes (required if that
  /// state requires it; the description names the state).
  SkillPorts ports() const;
};

/// The events a transition can name.
const std::vector<std::string>& trigger_events();

/// Reads and checks a definition file. Every problem goes into `diagnostics` with the file's
/// name, line, column and key path (an unreachable state is a warning); nullopt if there was any
/// error. A definition that (through nested machines) contains itself is an error.
/// `top_level` (the machine of a behaviour, not one nested in a state of another): also checks
/// the blackboard ports: a state whose skill requires a key that no state which can run before
/// it (a state reachable from `initial` from which this state is reachable) writes, or two states
/// giving one key different types, is an error at the state. A nested machine is not checked on
/// its own (its parent's states may write what it reads): its unmet reads become the ports of
/// its state in the parent (Definition::ports), checked there.
std::optional<Definition> load_definition(const std::filesystem::path& file,
                                          Diagnostics& diagnostics, bool top_level = true);

/// The parameters of the `state_machine` behaviour and skill.
struct MachineSettings {
  std::filesystem::path definition;  ///< required; resolved against the file that names it
};
/// Binds them for the behaviour (`top_level`) and the skill: `definition`, whose validator loads
/// and checks the whole file, so `pawprint check` reports the definition's errors too.
SettingsSchema<MachineSettings> machine_schema(bool top_level);

}  // namespace pawprint::state_machine
