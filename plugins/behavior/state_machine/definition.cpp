// SPDX-License-Identifier: Apache-2.0
#include "pawprint/state_machine/definition.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "pawprint/core/skill.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::state_machine {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys{"schema_version", "description", "initial", "states"};
const std::vector<std::string> kStateKeys{
    "name", "skill", "params", "timeout_s", "transitions", "max_visits", "after_max_visits"};
const std::vector<std::string> kTransitionKeys{"on", "event", "to", "finish"};
const std::vector<std::string> kDestinationKeys{"to", "finish"};

bool snake_case(const std::string& s) {
  if (s.empty() || s[0] < 'a' || s[0] > 'z') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// The definitions being loaded on this thread, outermost first: a nested machine that names one
// of them would recurse forever.
thread_local std::vector<std::string> loading;

std::string canonical_name(const fs::path& file) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(file, ec);
  return ec ? file.lexically_normal().string() : p.string();
}

struct LoadingGuard {
  explicit LoadingGuard(std::string file) { loading.push_back(std::move(file)); }
  ~LoadingGuard() { loading.pop_back(); }
  LoadingGuard(const LoadingGuard&) = delete;
  LoadingGuard& operator=(const LoadingGuard&) = delete;
};

std::string no_state_message(const std::string& name, const std::vector<std::string>& names) {
  std::string message = "no state named '" + name + "'";
  const std::string suggestion = closest_match(name, names);
  if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
  return message + "; states: " + (names.empty() ? std::string("none") : join(names));
}

// A `to:` (of a transition or an after_max_visits) and where it was written, for the target
// check after all states are read.
struct Target {
  std::string name;
  ConfigNode node;
};

// The `to:` or `finish:` of `node` (a transition or an after_max_visits, named `subject` in the
// messages) into `out`; a `to:` is queued in `targets` for the check once all states are read.
bool read_destination(const ConfigNode& node, const std::string& subject, Destination& out,
                      std::vector<Target>& targets) {
  const ConfigNode to = node["to"], finish = node["finish"];
  if (to.present() == finish.present()) {
    node.error(to.present() ? subject + " has either `to:` or `finish:`, not both"
                            : subject +
                                  " needs `to:` (a state) or `finish:` (the outcome word the "
                                  "behaviour ends with)");
    return false;
  }
  if (to.present()) {
    auto name = to.as_string();
    if (!name) return false;
    out.to = *name;
    targets.push_back({*name, to});
    return true;
  }
  auto word = finish.as_string();
  if (!word) return false;
  if (!snake_case(*word)) {
    finish.error("'" + *word +
                 "' is not an outcome word: expected snake_case, e.g. succeeded, not_found");
    return false;
  }
  out.finish = *word;
  return true;
}

// A state's max_visits and after_max_visits (each needs the other).
bool read_visit_limit(const ConfigNode& node, State& state, std::vector<Target>& targets) {
  const ConfigNode max = node["max_visits"], after = node["after_max_visits"];
  if (!max.present() && !after.present()) return true;
  bool ok = true;
  if (max.present()) {
    if (auto n = max.as_int()) {
      if (*n < 1) {
        max.error("expected an integer >= 1 (how often the state may be entered), got " +
                  max.yaml().Scalar());
        ok = false;
      } else {
        state.max_visits = *n;
      }
    } else {
      ok = false;
    }
  } else {
    after.error(
        "after_max_visits needs `max_visits: N` in the same state (how often the state "
        "may be entered before after_max_visits applies)");
    ok = false;
  }
  if (after.present()) {
    if (!after.expect_map()) return false;
    after.entries();  // reports duplicate keys
    after.check_keys(kDestinationKeys);
    if (!read_destination(after, "after_max_visits", state.after_max_visits, targets)) {
      ok = false;
    } else if (!state.name.empty() && state.after_max_visits.to == state.name) {
      after["to"].error("after_max_visits of state '" + state.name +
                        "' leads to the state itself, whose visits are used up; name another "
                        "state or use `finish:`");
      ok = false;
    }
  } else {
    max.error(
        "max_visits needs `after_max_visits: { to: STATE }` or `{ finish: WORD }` in the "
        "same state (where the machine goes instead of entering it once more)");
    ok = false;
  }
  return ok;
}

std::optional<Transition> read_transition(const ConfigNode& node, const State& state,
                                          const std::vector<std::string>& nested_finish_words,
                                          bool nested_machine, std::vector<Target>& targets) {
  if (!node.expect_map()) return std::nullopt;
  node.entries();  // reports duplicate keys
  node.check_keys(kTransitionKeys);
  Transition t;
  bool ok = true;
  const ConfigNode on = node["on"], event = node["event"];
  if (on.present() == event.present()) {
    node.error(on.present() ? "a transition has either `on:` or `event:`, not both"
                            : "a transition needs `on:` (succeeded, failed, timeout or an "
                              "outcome word) or `event:` (" +
                                  join(trigger_events()) + ")");
    ok = false;
  } else if (on.present()) {
    if (auto word = on.as_string()) {
      if (*word == "succeeded") {
        t.trigger = Trigger::succeeded;
      } else if (*word == "failed") {
        t.trigger = Trigger::failed;
      } else if (*word == "timeout") {
        t.trigger = Trigger::timeout;
        if (!state.timeout_s) {
          on.error("`on: timeout` never fires: state '" + state.name + "' has no timeout_s");
          ok = false;
        }
      } else if (!snake_case(*word)) {
        on.error("'" + *word +
                 "' is not an outcome word: expected succeeded, failed, timeout or a snake_case "
                 "outcome word of skill '" +
                 state.skill + "'");
        ok = false;
      } else if (nested_machine && std::find(nested_finish_words.begin(), nested_finish_words.end(),
                                             *word) == nested_finish_words.end()) {
        on.error(
            "the nested state machine of state '" + state.name + "' never finishes with '" + *word +
            "'; it finishes with " +
            (nested_finish_words.empty() ? std::string("nothing") : join(nested_finish_words)));
        ok = false;
      } else {
        t.trigger = Trigger::outcome;
        t.word = *word;
      }
    } else {
      ok = false;
    }
  } else if (auto name = event.as_string()) {
    const auto& events = trigger_events();
    if (std::find(events.begin(), events.end(), *name) == events.end()) {
      std::string message = "unknown event '" + *name + "'";
      const std::string suggestion = closest_match(*name, events);
      if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
      event.error(message + "; known: " + join(events));
      ok = false;
    } else {
      t.trigger = Trigger::event;
      t.word = *name;
    }
  } else {
    ok = false;
  }

  if (!read_destination(node, "a transition", t.next, targets)) ok = false;
  if (!ok) return std::nullopt;
  return t;
}

// The machine a nested state runs, read quietly (its own problems are reported by the validator
// of its `definition` parameter), for its finish words and ports.
std::optional<Definition> nested_definition(const ParamSet& params) {
  const fs::path file = machine_schema(false).fill(params).definition;
  if (file.empty()) return std::nullopt;
  Diagnostics scratch;
  return load_definition(file, scratch, false);
}

// Per state: whether it is reachable from the initial state, and the states reachable from it in
// one or more steps (along every `to:` of transitions and after_max_visits).
struct Reach {
  std::vector<bool> from_initial;
  std::vector<std::vector<bool>> from;  // from[w][s]: s can run after w
};

Reach reachability(const Definition& def) {
  const std::size_t n = def.states.size();
  std::vector<std::vector<std::size_t>> next(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto add = [&](const Destination& d) {
      if (!d.to.empty()) next[i].push_back(static_cast<std::size_t>(def.index_of(d.to)));
    };
    for (const Transition& t : def.states[i].transitions) add(t.next);
    add(def.states[i].after_max_visits);
  }
  const auto successors = [&](std::size_t start) {
    std::vector<bool> seen(n, false);
    std::deque<std::size_t> queue(next[start].begin(), next[start].end());
    while (!queue.empty()) {
      const std::size_t s = queue.front();
      queue.pop_front();
      if (seen[s]) continue;
      seen[s] = true;
      queue.insert(queue.end(), next[s].begin(), next[s].end());
    }
    return seen;
  };
  Reach r;
  for (std::size_t i = 0; i < n; ++i) r.from.push_back(successors(i));
  r.from_initial.assign(n, false);
  const int initial = def.index_of(def.initial);
  if (initial >= 0) {
    r.from_initial = r.from[static_cast<std::size_t>(initial)];
    r.from_initial[static_cast<std::size_t>(initial)] = true;
  }
  return r;
}

// A key a reachable state reads that no state which can run before it writes.
struct UnmetRead {
  std::size_t state;
  SkillPort port;
  std::vector<std::string> writers;  // the states that do write it (none of which runs before)
};

std::vector<UnmetRead> unmet_reads(const Definition& def, const Reach& reach) {
  std::vector<UnmetRead> out;
  for (std::size_t s = 0; s < def.states.size(); ++s) {
    if (!reach.from_initial[s]) continue;  // never runs (a warning of its own)
    for (const SkillPort& port : def.states[s].ports.list()) {
      if (port.access != PortAccess::read) continue;
      bool met = false;
      std::vector<std::string> writers;
      for (std::size_t w = 0; w < def.states.size() && !met; ++w) {
        if (!reach.from_initial[w] || !def.states[w].ports.find(port.key, PortAccess::write))
          continue;
        if (reach.from[w][s]) {
          met = true;
        } else {
          writers.push_back("'" + def.states[w].name + "'");
        }
      }
      if (!met) out.push_back({s, port, writers});
    }
  }
  return out;
}

std::string state_label(const State& s) {
  return "state '" + s.name + "' (skill '" + s.skill + "')";
}

// The top-level ports check (load_definition, top_level): unmet required reads and one key with
// two types, each an error at the state.
void check_ports(const Definition& def, const std::vector<ConfigNode>& state_nodes) {
  const Reach reach = reachability(def);
  for (const UnmetRead& u : unmet_reads(def, reach)) {
    if (!u.port.required) continue;
    const State& s = def.states[u.state];
    std::string message =
        state_label(s) + " reads blackboard key '" + u.port.key + "' (" + u.port.type + ")";
    if (s.skill == "state_machine") message += ", " + u.port.description + ",";
    message += " but no state that can run before it writes it";
    message += u.writers.empty()
                   ? "; no state of this machine writes it"
                   : "; written only by " + join(u.writers) + ", which cannot run before it";
    state_nodes[u.state].error(message);
  }
  // One key, one type: the first state (in file order) that names a key sets its type.
  std::map<std::string, std::pair<std::size_t, const SkillPort*>> first;
  for (std::size_t s = 0; s < def.states.size(); ++s) {
    if (!reach.from_initial[s]) continue;
    for (const SkillPort& port : def.states[s].ports.list()) {
      const auto [it, inserted] = first.emplace(port.key, std::make_pair(s, &port));
      if (inserted || it->second.second->type == port.type) continue;
      const SkillPort& other = *it->second.second;
      state_nodes[s].error(state_label(def.states[s]) + " " + port_access_name(port.access) +
                           "s blackboard key '" + port.key + "' as a " + port.type + ", but " +
                           state_label(def.states[it->second.first]) + " " +
                           port_access_name(other.access) + "s it as a " + other.type);
    }
  }
}

}  // namespace

const std::vector<std::string>& trigger_events() {
  static const std::vector<std::string> kEvents{"mark_seen", "mark_lost"};
  return kEvents;
}

int Definition::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> Definition::finish_words() const {
  std::vector<std::string> out;
  auto add = [&](const Destination& d) {
    if (!d.finish.empty() && std::find(out.begin(), out.end(), d.finish) == out.end()) {
      out.push_back(d.finish);
    }
  };
  for (const State& s : states) {
    for (const Transition& t : s.transitions) add(t.next);
    add(s.after_max_visits);
  }
  return out;
}

SkillPorts Definition::ports() const {
  SkillPorts out;
  out.note("a nested machine: the ports of its definition's states (" + file + ")");
  const Reach reach = reachability(*this);
  for (const UnmetRead& u : unmet_reads(*this, reach)) {
    if (out.find(u.port.key, PortAccess::read)) continue;
    SkillPort p = u.port;
    p.description = "read by its " + state_label(states[u.state]) + " of " + file;
    out.add(p);
  }
  for (std::size_t s = 0; s < states.size(); ++s) {
    if (!reach.from_initial[s]) continue;
    for (const SkillPort& port : states[s].ports.list()) {
      if (port.access != PortAccess::write || out.find(port.key, PortAccess::write)) continue;
      SkillPort p = port;
      p.required = false;
      p.description = "written by its " + state_label(states[s]) + " of " + file;
      out.add(p);
    }
  }
  return out;
}

std::optional<Definition> load_definition(const fs::path& file, Diagnostics& diagnostics,
                                          bool top_level) {
  const std::size_t errors_before = diagnostics.error_count();
  const auto root_node = load_yaml_file(file, diagnostics);
  if (!root_node) return std::nullopt;
  const ConfigNode& root = *root_node;
  if (!root.present()) {
    root.error("the file is empty; expected a behaviour definition with keys " + join(kTopKeys));
    return std::nullopt;
  }
  if (!root.expect_map()) return std::nullopt;
  const LoadingGuard guard(canonical_name(file));
  root.entries();  // reports duplicate keys
  root.check_keys(kTopKeys);

  Definition def;
  def.file = file.string();
  if (root.require("schema_version")) {
    if (auto n = root["schema_version"].as_int(); n && *n != 1) {
      root["schema_version"].error("unsupported schema_version " + std::to_string(*n) +
                                   "; this pawprint reads 1");
    }
  }
  if (const ConfigNode d = root["description"]; d.present()) {
    if (auto text = d.as_string()) def.description = *text;
  }
  std::optional<ConfigNode> initial_node;
  if (root.require("initial")) {
    initial_node = root["initial"];
    if (auto name = initial_node->as_string()) def.initial = *name;
  }

  const Registry& registry = Registry::instance();
  std::vector<Target> targets;
  std::map<std::string, int> first_line;  // state name → line of its first definition
  std::vector<ConfigNode> name_nodes;     // of the states kept in def.states
  std::vector<ConfigNode> state_nodes;    // the same states' maps
  if (root.require("states")) {
    const ConfigNode states = root["states"];
    if (!states.is_sequence() || states.size() == 0) {
      states.error("expected a non-empty list of states (each with name, skill, transitions)");
    } else {
      for (const ConfigNode& node : states.elements()) {
        if (!node.expect_map()) continue;
        node.entries();
        node.check_keys(kStateKeys, "key of a state");
        State state;
        bool ok = true;
        const ConfigNode name_node = node["name"];
        if (!node.require("name")) {
          ok = false;
        } else if (auto name = name_node.as_string()) {
          state.name = *name;
          if (!snake_case(*name)) {
            name_node.error("state names must be snake_case ([a-z][a-z0-9_]*), e.g. search");
            ok = false;
          } else if (auto it = first_line.find(*name); it != first_line.end()) {
            name_node.error("duplicate state name '" + *name + "' (first defined on line " +
                            std::to_string(it->second) + ")");
            ok = false;
          } else {
            first_line[*name] = name_node.line();
          }
        } else {
          ok = false;
        }

        if (const ConfigNode timeout = node["timeout_s"]; timeout.present()) {
          if (auto v = timeout.as_number()) {
            if (!(*v > 0.0) || !std::isfinite(*v)) {
              timeout.error("expected a number > 0 (seconds), got " + timeout.yaml().Scalar());
              ok = false;
            } else {
              state.timeout_s = *v;
            }
          } else {
            ok = false;
          }
        }

        if (!read_visit_limit(node, state, targets)) ok = false;

        const PluginInfo* info = nullptr;
        if (!node.require("skill")) {
          ok = false;
        } else if (auto skill = node["skill"].as_string()) {
          state.skill = *skill;
          info = registry.find(Skill::kStage, *skill);
          if (info == nullptr) {
            node["skill"].error(registry.unknown_name_message(Skill::kStage, *skill));
            ok = false;
          }
        } else {
          ok = false;
        }
        std::vector<std::string> nested_words;
        const bool nested = info != nullptr && info->name == "state_machine";
        if (info != nullptr) {
          const std::size_t before = diagnostics.error_count();
          state.params =
              validate_params(node["params"], info->schema(), "skill plugin '" + info->name + "'");
          if (diagnostics.error_count() != before) ok = false;
          if (nested && ok) {
            if (const auto machine = nested_definition(state.params)) {
              nested_words = machine->finish_words();
              state.ports = machine->ports();
            }
          } else if (!nested) {
            state.ports = info->ports();
          }
        } else if (const ConfigNode params = node["params"]; params.present()) {
          params.expect_map();
        }

        if (const ConfigNode transitions = node["transitions"]; transitions.present()) {
          if (!transitions.is_sequence()) {
            transitions.error("expected a list of transitions, e.g. [{ on: succeeded, to: next }]");
            ok = false;
          } else {
            for (const ConfigNode& t : transitions.elements()) {
              // Without a valid skill the nested-outcome check cannot be made; skip it then.
              auto transition = read_transition(t, state, nested_words, nested && ok, targets);
              if (transition) {
                state.transitions.push_back(*transition);
              } else {
                ok = false;
              }
            }
          }
        }
        if (ok) {
          def.states.push_back(std::move(state));
          name_nodes.push_back(name_node);
          state_nodes.push_back(node);
        }
      }
    }
  }

  // Names are checked against every state that has a valid name, even if the state itself had
  // other errors, so that one mistake gives one message.
  std::vector<std::string> names;
  for (const auto& [name, line] : first_line) names.push_back(name);
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return first_line[a] < first_line[b];
  });
  auto known = [&](const std::string& name) { return first_line.count(name) != 0; };
  if (initial_node && !def.initial.empty() && !known(def.initial)) {
    initial_node->error(no_state_message(def.initial, names));
  }
  for (const Target& t : targets) {
    if (!known(t.name)) t.node.error(no_state_message(t.name, names));
  }
  if (diagnostics.error_count() != errors_before) return std::nullopt;

  // Reachability, from the initial state along every `to:` (of transitions and
  // after_max_visits).
  std::set<std::string> reached{def.initial};
  std::deque<std::string> queue{def.initial};
  while (!queue.empty()) {
    const State& s = def.states[static_cast<std::size_t>(def.index_of(queue.front()))];
    queue.pop_front();
    auto visit = [&](const Destination& d) {
      if (!d.to.empty() && reached.insert(d.to).second) queue.push_back(d.to);
    };
    for (const Transition& t : s.transitions) visit(t.next);
    visit(s.after_max_visits);
  }
  for (std::size_t i = 0; i < def.states.size(); ++i) {
    if (reached.count(def.states[i].name) == 0) {
      name_nodes[i].warning("state '" + def.states[i].name +
                            "' is unreachable from the initial state '" + def.initial + "'");
    }
  }
  if (top_level) {
    check_ports(def, state_nodes);
    if (diagnostics.error_count() != errors_before) return std::nullopt;
  }
  return def;
}

SettingsSchema<MachineSettings> machine_schema(bool top_level) {
  SettingsSchema<MachineSettings> s;
  s.path("definition", &MachineSettings::definition,
         "the behaviour definition (states, skills, transitions; docs/behaviors.md), "
         "relative to the file that names it")
      .require()
      .existing()
      .validate([top_level](const ConfigNode& node) {
        const auto value = node.as_string();
        if (!value) return;
        const fs::path file = node.resolve_path(*value);
        const std::string name = canonical_name(file);
        if (std::find(loading.begin(), loading.end(), name) != loading.end()) {
          std::vector<std::string> chain(std::find(loading.begin(), loading.end(), name),
                                         loading.end());
          chain.push_back(name);
          node.error("the definition contains itself: " + join(chain, " -> "));
          return;
        }
        load_definition(file, node.diagnostics(), top_level);
      });
  return s;
}

}  // namespace pawprint::state_machine
