// SPDX-License-Identifier: Apache-2.0
// Documentation generated from the registry's schemas (docs/config_reference.md and
// `pawprint schema`).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "pawprint/runtime/registry.hpp"

namespace pawprint {

/// One plugin's parameters as a Markdown section (heading, description, table; for a skill also
/// its blackboard ports).
std::string schema_markdown(const PluginInfo& info);
/// The whole config reference: the file's top-level keys, then every built-in plugin by stage.
std::string config_reference_markdown();
/// One plugin's schema as JSON (name, stage, description, parameters with type, default, range;
/// for a skill `ports`, each with key, type, access (read or write), required and description,
/// and `ports_note` if it has one).
nlohmann::json schema_json(const PluginInfo& info);
/// Blackboard ports as a JSON array (as in schema_json).
nlohmann::json ports_json(const SkillPorts& ports);

}  // namespace pawprint
