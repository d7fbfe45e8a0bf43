// SPDX-License-Identifier: Apache-2.0
// Documentation generated from the registry's schemas (docs/config_reference.md and
// `pawprint schema`).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "pawprint/runtime/registry.hpp"

namespace pawprint {

/// One plugin's parameters as a Markdown section (heading, description, table).
std::string schema_markdown(const PluginInfo& info);
/// The whole config reference: the file's top-level keys, then every built-in plugin by stage.
std::string config_reference_markdown();
/// One plugin's schema as JSON (name, stage, description, parameters with type, default, range).
nlohmann::json schema_json(const PluginInfo& info);

}  // namespace pawprint
