// SPDX-License-Identifier: Apache-2.0
#include "pawprint/runtime/registry.hpp"

#include <algorithm>
#include <cctype>

#include "pawprint/core/errors.hpp"

namespace pawprint {
namespace {

bool valid_name(const std::string& name) {
  if (name.empty() || !std::islower(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) ||
           std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::size_t stage_rank(const std::string& stage) {
  const auto& stages = Registry::stages();
  return static_cast<std::size_t>(std::find(stages.begin(), stages.end(), stage) - stages.begin());
}

}  // namespace

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

const std::vector<std::string>& Registry::stages() {
  static const std::vector<std::string> kStages{"backend", "detection", "mapping",
                                                "reach",   "behavior",  "skill"};
  return kStages;
}

void Registry::add(PluginInfo info) {
  // __FILE__ is relative to the build folder when ccache's base_dir rewrites the compiler's
  // paths ("../plugins/x/x.cpp" from build/): name the file from the source root all the same.
  while (info.source.rfind("../", 0) == 0) info.source.erase(0, 3);
  if (staging_) {
    staged_.push_back(std::move(info));
    return;
  }
  if (!valid_name(info.name)) {
    problems_.push_back("plugin name '" + info.name + "' registered by " + info.source +
                        " is not snake_case ([a-z][a-z0-9_]*)");
    return;
  }
  if (const PluginInfo* existing = find(info.stage, info.name)) {
    problems_.push_back(info.stage + " plugin '" + info.name + "' is registered twice: by " +
                        existing->source + " and by " + info.source);
    return;
  }
  plugins_.push_back(std::move(info));
}

void Registry::check() const {
  if (problems_.empty()) return;
  std::string message = "plugin registration failed:";
  for (const auto& p : problems_) message += "\n  " + p;
  throw PluginLoadError(message);
}

const PluginInfo* Registry::find(std::string_view stage, std::string_view name) const {
  for (const auto& p : plugins_) {
    if (p.stage == stage && p.name == name) return &p;
  }
  return nullptr;
}

std::vector<const PluginInfo*> Registry::list(std::string_view stage) const {
  std::vector<const PluginInfo*> out;
  for (const auto& p : plugins_) {
    if (stage.empty() || p.stage == stage) out.push_back(&p);
  }
  std::sort(out.begin(), out.end(), [](const PluginInfo* a, const PluginInfo* b) {
    const auto ra = stage_rank(a->stage), rb = stage_rank(b->stage);
    return ra != rb ? ra < rb : a->name < b->name;
  });
  return out;
}

std::vector<std::string> Registry::names(std::string_view stage) const {
  std::vector<std::string> out;
  for (const PluginInfo* p : list(stage)) out.push_back(p->name);
  return out;
}

std::vector<const PluginInfo*> Registry::find_any_stage(std::string_view name) const {
  std::vector<const PluginInfo*> out;
  for (const PluginInfo* p : list()) {
    if (p->name == name) out.push_back(p);
  }
  return out;
}

std::string Registry::unknown_name_message(std::string_view stage, std::string_view name) const {
  const std::vector<std::string> registered = names(stage);
  std::string message = "no " + std::string(stage) + " plugin named '" + std::string(name) + "'";
  const std::string suggestion = closest_match(name, registered);
  if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
  message += "; registered: " + (registered.empty() ? std::string("none") : join(registered));
  for (const PluginInfo* other : find_any_stage(name)) {
    message += "; '" + std::string(name) + "' is a " + other->stage + " plugin";
  }
  return message;
}

void Registry::begin_staging() {
  staging_ = true;
  staged_.clear();
}

std::vector<PluginInfo> Registry::end_staging() {
  staging_ = false;
  return std::move(staged_);
}

void Registry::commit(std::vector<PluginInfo> infos) {
  std::vector<std::string> errors;
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const PluginInfo& info = infos[i];
    if (!valid_name(info.name)) {
      errors.push_back("plugin name '" + info.name + "' from " + info.source +
                       " is not snake_case ([a-z][a-z0-9_]*)");
    }
    if (const PluginInfo* existing = find(info.stage, info.name)) {
      errors.push_back(info.stage + " plugin '" + info.name + "' from " + info.source +
                       " is already registered by " + existing->source);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (infos[j].stage == info.stage && infos[j].name == info.name) {
        errors.push_back(info.stage + " plugin '" + info.name + "' is registered twice in " +
                         info.source);
      }
    }
  }
  if (!errors.empty()) throw PluginLoadError(join(errors, "; "));
  for (auto& info : infos) plugins_.push_back(std::move(info));
}

void Registry::remove_for_test(std::string_view stage, std::string_view name) {
  plugins_.erase(
      std::remove_if(plugins_.begin(), plugins_.end(),
                     [&](const PluginInfo& p) { return p.stage == stage && p.name == name; }),
      plugins_.end());
}

}  // namespace pawprint
