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
#pragma once

#include <any>
#include <map>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/errors.hpp"

namespace pawprint {

/// Named values shared by the skills of one behaviour (e.g. the located mark, the chosen paw).
/// One writer per key by convention; the keys a skill reads and writes are listed in its
/// description and README. Reading a missing key or the wrong type is a PluginError that names
/// the key, so a miswired state machine fails loudly instead of reaching for a default.
class Blackboard {
 public:
  template <typename T>
  void set(const std::string& key, T value) {
    values_[key] = std::move(value);
  }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  void erase(const std::string& key) { values_.erase(key); }
  void clear() { values_.clear(); }
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& [key, value] : values_) out.push_back(key);
    return out;
  }
  /// The value, or null if the key is absent. Throws PluginError if it holds another type.
  template <typename T>
  const T* find(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) return nullptr;
    const T* value = std::any_cast<T>(&it->second);
    if (value == nullptr) {
      throw PluginError("blackboard key '" + key + "' holds a " + it->second.type().name() +
                        ", not the " + typeid(T).name() + " asked for");
    }
    return value;
  }
  /// The value; throws PluginError naming the key (and the keys present) if it is absent.
  template <typename T>
  const T& get(const std::string& key) const {
    if (const T* value = find<T>(key)) return *value;
    std::string present;
    for (const auto& [k, v] : values_) present += (present.empty() ? "" : ", ") + k;
    throw PluginError("blackboard has no key '" + key +
                      "' (present: " + (present.empty() ? "none" : present) + ")");
  }

 private:
  std::map<std::string, std::any> values_;
};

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
