// SPDX-License-Identifier: Apache-2.0
#include "pawprint/runtime/schema_docs.hpp"

#include <filesystem>

namespace pawprint {
namespace {

std::string cell(std::string s) {
  for (std::size_t pos = 0; (pos = s.find('|', pos)) != std::string::npos; pos += 2) {
    s.replace(pos, 1, "\\|");
  }
  return s;
}

std::string range_cell(const ParamSpec& spec) {
  if (spec.type == ParamType::choice) return join(spec.choices, ", ");
  std::string e = spec.expectation();
  return e;
}

std::string port_use(const SkillPort& p) {
  return std::string(p.access == PortAccess::read ? (p.required ? "reads" : "may read")
                                                  : (p.required ? "writes" : "may write"));
}

// A skill's blackboard ports as a Markdown table ("" for other stages).
std::string ports_markdown(const PluginInfo& info) {
  if (info.stage != Skill::kStage) return "";
  const SkillPorts ports = info.ports();
  std::string out = "\nBlackboard";
  if (!ports.note().empty()) out += " (" + cell(ports.note()) + ")";
  if (ports.empty()) return out + (ports.note().empty() ? ": no keys.\n" : ".\n");
  out += ":\n\n| key | type | use | description |\n|---|---|---|---|\n";
  for (const SkillPort& p : ports.list()) {
    out += "| `" + p.key + "` | `" + cell(p.type) + "` | " + port_use(p) + " | " +
           cell(p.description) + " |\n";
  }
  return out;
}

}  // namespace

std::string schema_markdown(const PluginInfo& info) {
  std::string out = "### `" + info.name + "` (" + info.stage + ")\n\n" + info.description +
                    "\n\nSource: `" + info.source + "`\n\n";
  const ParamSchema schema = info.schema();
  if (schema.specs().empty()) return out + "No parameters.\n" + ports_markdown(info);
  out += "| key | type | default | valid values | description |\n|---|---|---|---|---|\n";
  for (const auto& spec : schema.specs()) {
    out += "| `" + spec.key + "` | " + std::string(param_type_name(spec.type)) + " | " +
           cell(spec.default_text()) + " | " + cell(range_cell(spec)) + " | " +
           cell(spec.description) + " |\n";
  }
  return out + ports_markdown(info);
}

nlohmann::json ports_json(const SkillPorts& ports) {
  nlohmann::json out = nlohmann::json::array();
  for (const SkillPort& p : ports.list()) {
    out.push_back({{"key", p.key},
                   {"type", p.type},
                   {"access", port_access_name(p.access)},
                   {"required", p.required},
                   {"description", p.description}});
  }
  return out;
}

std::string config_reference_markdown() {
  std::string out =
      "# Configuration reference\n\n"
      "Generated from the plugin registry by `pawprint schema --all --markdown`; do not edit by "
      "hand (a test fails when this file is stale). Regenerate with\n"
      "`./build/pawprint schema --all --markdown > docs/config_reference.md`.\n\n"
      "## Top-level keys\n\n"
      "| key | what |\n|---|---|\n"
      "| `schema_version` | integer, 1 |\n"
      "| `plugins.load` | list of external plugin libraries (`.so`), relative to this file |\n"
      "| `robot.description` | robot description file, e.g. `robots/ers7.yaml` |\n"
      "| `backend` | `{ plugin: NAME, params: {...} }`, a backend plugin |\n"
      "| `scheduler` | `period_ms` (number in [1, 1000], default 32), `realtime` (bool, default "
      "false), `mark_lost_after_frames` (integer >= 1, default 5), `max_ticks` (integer >= 0, "
      "default 0 = no limit) |\n"
      "| `mark` | the mark model (docs/detection.md, \"The floor check\"): `shape` (one of square, "
      "disc, any, default square), `size_m` (number in [0.005, 1], default 0.04), "
      "`size_tolerance` (number in (0, 1), default 0.25), `max_elongation` (number in [1, 10], "
      "default 1.15), `color` (one of red, orange, yellow, green, cyan, blue, magenta, any, "
      "default red), `hue_tolerance_deg` (number in (0, 90], default 10), `min_saturation` "
      "(number in [0, 0.95], default 0.25); absent: no floor check |\n"
      "| `pipeline.detection` | `{ plugin: NAME, params: {...} }`, a detection plugin |\n"
      "| `pipeline.mapping` | `{ plugin: NAME, params: {...} }`, a mapping plugin |\n"
      "| `pipeline.reach` | map of instance name → `{ plugin: NAME, params: {...} }`, reach "
      "plugins |\n"
      "| `behavior` | `{ plugin: NAME, params: {...} }`, a behaviour plugin |\n\n"
      "## Plugins\n";
  for (const std::string& stage : Registry::stages()) {
    // Test doubles (registered from tests/) and external libraries are not part of the reference.
    std::vector<const PluginInfo*> plugins;
    for (const PluginInfo* info : Registry::instance().list(stage)) {
      const bool test_double = info->source.rfind("tests/", 0) == 0;
      const bool external = info->source.find(".so (") != std::string::npos;
      if (!test_double && !external) plugins.push_back(info);
    }
    out += "\n## Stage `" + stage + "`\n\n";
    if (plugins.empty()) {
      out += "No built-in plugin yet.\n";
      continue;
    }
    for (const PluginInfo* info : plugins) out += "\n" + schema_markdown(*info);
  }
  return out;
}

nlohmann::json schema_json(const PluginInfo& info) {
  nlohmann::json params = nlohmann::json::array();
  const ParamSchema schema = info.schema();
  for (const auto& spec : schema.specs()) {
    nlohmann::json p{{"key", spec.key},
                     {"type", std::string(param_type_name(spec.type))},
                     {"required", spec.required},
                     {"default", spec.default_text()},
                     {"valid", spec.expectation()},
                     {"description", spec.description}};
    if (spec.min) p["min"] = *spec.min;
    if (spec.max) p["max"] = *spec.max;
    if (!spec.choices.empty()) p["choices"] = spec.choices;
    params.push_back(p);
  }
  nlohmann::json out{{"name", info.name},
                     {"stage", info.stage},
                     {"description", info.description},
                     {"source", info.source},
                     {"parameters", params}};
  if (info.stage == Skill::kStage) {
    const SkillPorts ports = info.ports();
    out["ports"] = ports_json(ports);
    if (!ports.note().empty()) out["ports_note"] = ports.note();
  }
  return out;
}

}  // namespace pawprint
