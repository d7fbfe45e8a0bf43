// SPDX-License-Identifier: Apache-2.0
#include "machine.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "nested.hpp"
#include "pawprint/core/events.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::state_machine {
namespace {

// State timing goes to stderr, so that commands printing results on stdout stay parseable.
spdlog::logger& logger() {
  static std::shared_ptr<spdlog::logger> instance = [] {
    if (auto existing = spdlog::get("state_machine")) return existing;
    return spdlog::stderr_color_mt("state_machine");
  }();
  return *instance;
}

// Scheduler time is a sum of periods; a timeout written as a multiple of the period must not be
// missed by a rounding error.
constexpr double kTimeEpsilon_s = 1e-9;

std::string trigger_text(const Transition& t) {
  switch (t.trigger) {
    case Trigger::succeeded:
      return "on: succeeded";
    case Trigger::failed:
      return "on: failed";
    case Trigger::timeout:
      return "on: timeout";
    case Trigger::outcome:
      return "on: " + t.word;
    case Trigger::event:
      return "event: " + t.word;
  }
  return "?";
}

// The machine's result for `finish: WORD`: status succeeded iff WORD is `succeeded`.
SkillResult finish_result(const std::string& word, std::string reason) {
  return {word == "succeeded" ? BehaviorStatus::succeeded : BehaviorStatus::failed, word,
          std::move(reason)};
}

}  // namespace

Machine::Machine(Definition definition, const PluginContext& owner, std::string state_prefix)
    : definition_(std::move(definition)), owner_(owner), prefix_(std::move(state_prefix)) {
  const Registry& registry = Registry::instance();
  const std::filesystem::path folder = std::filesystem::path(definition_.file).parent_path();
  for (const State& state : definition_.states) {
    std::unique_ptr<Skill> skill = registry.create<Skill>(state.skill);
    if (!skill) throw PluginError(registry.unknown_name_message(Skill::kStage, state.skill));
    if (auto* nested = dynamic_cast<NestedMachine*>(skill.get())) {
      nested->set_state_prefix(prefix_ + state.name + "/");
    }
    PluginContext context = owner_;
    context.instance = owner_.instance + "/" + state.name;
    context.plugin = state.skill;
    context.config_dir = folder;
    try {
      skill->configure(state.params, context);
    } catch (const ConfigError&) {
      throw;  // already names its file and line
    } catch (const std::exception& e) {
      throw PluginError("state '" + prefix_ + state.name + "': skill '" + state.skill +
                        "' failed to configure: " + e.what());
    }
    skills_.push_back(std::move(skill));
  }
  visits_.assign(definition_.states.size(), 0);
}

Machine::~Machine() = default;

std::string Machine::current_state() const {
  return current_ < 0 ? std::string()
                      : prefix_ + definition_.states[static_cast<std::size_t>(current_)].name;
}

std::vector<boost::signals2::connection> Machine::start() {
  stop();
  result_ = SkillResult::running();
  pending_events_.clear();
  visits_.assign(definition_.states.size(), 0);
  std::vector<boost::signals2::connection> connections;
  if (owner_.events != nullptr) {
    connections.push_back(owner_.events->mark_seen.connect([this](const Detection&) {
      if (!finished()) pending_events_.emplace_back("mark_seen");
    }));
    connections.push_back(owner_.events->mark_lost.connect([this] {
      if (!finished()) pending_events_.emplace_back("mark_lost");
    }));
  }
  return connections;
}

void Machine::stop() {
  if (current_ >= 0) leave(BehaviorStatus::running, last_time_s_);
}

void Machine::enter(int index, double time_s) {
  const State& state = definition_.states[static_cast<std::size_t>(index)];
  const std::string name = prefix_ + state.name;
  try {
    skills_[static_cast<std::size_t>(index)]->activate();
  } catch (const std::exception& e) {
    const std::string what =
        "state '" + name + "' (skill '" + state.skill + "'): activate failed: " + e.what();
    finish(SkillResult::failed("fault", what), time_s);
    throw PluginError(what);
  }
  current_ = index;
  ++visits_[static_cast<std::size_t>(index)];
  entered_at_s_ = time_s;
  logger().info("{}: state '{}' entered at {:.3f} s", owner_.instance, name, time_s);
  if (owner_.events != nullptr) owner_.events->state_entered(name);
}

bool Machine::go_to(int index, const std::string& last_reason, double time_s) {
  const std::string last = last_reason.empty() ? "" : "; last: " + last_reason;
  std::vector<int> used_up;  // the states passed over on the way
  std::string chain;         // "state 'a' entered 3 times (max_visits), then ..."
  while (true) {
    const State& state = definition_.states[static_cast<std::size_t>(index)];
    const std::int64_t visits = visits_[static_cast<std::size_t>(index)];
    if (!state.max_visits || visits < *state.max_visits) {
      enter(index, time_s);
      return true;
    }
    const std::string name = prefix_ + state.name;
    if (std::find(used_up.begin(), used_up.end(), index) != used_up.end()) {
      finish(SkillResult::failed("no_transition", fmt::format("after_max_visits cycle: {}, then "
                                                              "'{}' again{}",
                                                              chain, name, last)),
             time_s);
      return false;
    }
    used_up.push_back(index);
    chain += fmt::format("{}state '{}' entered {} time{} (max_visits)",
                         chain.empty() ? "" : ", then ", name, visits, visits == 1 ? "" : "s");
    const Destination& next = state.after_max_visits;
    logger().info(
        "{}: state '{}' not entered at {:.3f} s, it was entered {} times (max_visits); "
        "after_max_visits: {}",
        owner_.instance, name, time_s, visits,
        next.to.empty() ? "finish '" + next.finish + "'" : "to '" + prefix_ + next.to + "'");
    if (!next.finish.empty()) {
      finish(finish_result(next.finish, chain + last), time_s);
      return false;
    }
    index = definition_.index_of(next.to);
  }
}

void Machine::leave(BehaviorStatus status, double time_s, const std::string& why) {
  const std::size_t index = static_cast<std::size_t>(current_);
  const State& state = definition_.states[index];
  const std::string name = prefix_ + state.name;
  current_ = -1;
  // Deactivating also drops every connection the skill hold()s (even if it throws).
  try {
    skills_[index]->deactivate();
  } catch (const std::exception& e) {
    const std::string what =
        "state '" + name + "' (skill '" + state.skill + "'): deactivate failed: " + e.what();
    finish(SkillResult::failed("fault", what), time_s);
    throw PluginError(what);
  }
  logger().info("{}: state '{}' left at {:.3f} s after {:.3f} s ({}{}{})", owner_.instance, name,
                time_s, time_s - entered_at_s_, behavior_status_name(status),
                why.empty() ? "" : ": ", why);
  if (owner_.events != nullptr) owner_.events->state_exited(name, status);
}

void Machine::finish(SkillResult result, double time_s) {
  logger().info("{}: finished at {:.3f} s with outcome '{}': {}", owner_.instance, time_s,
                result.outcome, result.reason);
  result_ = std::move(result);
}

SkillResult Machine::tick(TickContext& context, Blackboard& blackboard) {
  last_time_s_ = context.time_s;
  if (finished()) return result_;
  if (current_ < 0 && !go_to(definition_.index_of(definition_.initial), "", context.time_s)) {
    return result_;
  }
  const std::size_t index = static_cast<std::size_t>(current_);
  const State& state = definition_.states[index];
  const std::string name = prefix_ + state.name;

  SkillTick skill_tick{context, blackboard, context.time_s - entered_at_s_};
  SkillResult r;
  try {
    r = skills_[index]->tick(skill_tick);
  } catch (const std::exception& e) {
    const std::string what = "state '" + name + "' (skill '" + state.skill + "'): " + e.what();
    try {
      leave(BehaviorStatus::failed, context.time_s);
    } catch (...) {  // the first error is the one to report
    }
    finish(SkillResult::failed("fault", what), context.time_s);
    throw PluginError(what);
  }
  const bool done = r.status != BehaviorStatus::running;
  const bool timed_out =
      state.timeout_s && skill_tick.time_in_state_s + kTimeEpsilon_s >= *state.timeout_s;
  std::vector<std::string> events;
  events.swap(pending_events_);

  for (const Transition& t : state.transitions) {
    bool match = false;
    switch (t.trigger) {
      case Trigger::succeeded:
        match = r.status == BehaviorStatus::succeeded;
        break;
      case Trigger::failed:
        match = r.status == BehaviorStatus::failed;
        break;
      case Trigger::timeout:
        match = timed_out;
        break;
      case Trigger::outcome:
        match = done && r.outcome == t.word;
        break;
      case Trigger::event:
        match = std::find(events.begin(), events.end(), t.word) != events.end();
        break;
    }
    if (!match) continue;
    std::string reason = r.reason;
    if (reason.empty()) {
      reason = done ? fmt::format("state '{}' finished with outcome '{}'", name, r.outcome)
                    : fmt::format("state '{}' left after {:.3f} s ({})", name,
                                  skill_tick.time_in_state_s, trigger_text(t));
    }
    std::string why;  // the outcome where it says more than the status, and the reason
    if (done && r.outcome != behavior_status_name(r.status)) why = r.outcome;
    if (done && !r.reason.empty()) why += (why.empty() ? "" : ", ") + r.reason;
    leave(r.status, context.time_s, why);
    if (!t.next.finish.empty()) {
      finish(finish_result(t.next.finish, reason), context.time_s);
      return result_;
    }
    if (!go_to(definition_.index_of(t.next.to), reason, context.time_s)) return result_;
    return SkillResult::running();
  }

  if (done || timed_out) {
    leave(r.status, context.time_s);
    if (done) {
      finish(SkillResult::failed(
                 "no_transition",
                 fmt::format("state '{}' finished with outcome '{}' and has no "
                             "transition for it{}",
                             name, r.outcome, r.reason.empty() ? "" : " (" + r.reason + ")")),
             context.time_s);
    } else {
      finish(
          SkillResult::failed("timed_out", fmt::format("state '{}' timed out after {} s and has no "
                                                       "`on: timeout` transition",
                                                       name, *state.timeout_s)),
          context.time_s);
    }
    return result_;
  }
  return SkillResult::running();
}

}  // namespace pawprint::state_machine
