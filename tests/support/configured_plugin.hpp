// SPDX-License-Identifier: Apache-2.0
// A registered plugin made the way a pipeline makes it (created, parameters validated against its
// schema, configured, activated), for tests that drive one stage directly.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "pawprint/core/config_node.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::test {

/// The `Interface` plugin `name` with parameters `params_yaml` (a YAML map; empty: the schema's
/// defaults), configured with `context` (instance "pipeline.<stage>" and plugin name filled in)
/// and activated. An unknown name or invalid parameters are a test failure and give null.
template <typename Interface>
std::unique_ptr<Interface> configured_plugin(const std::string& name,
                                             const std::string& params_yaml = "",
                                             PluginContext context = {}) {
  const PluginInfo* info = Registry::instance().find(Interface::kStage, name);
  if (info == nullptr) {
    ADD_FAILURE() << "no " << Interface::kStage << " plugin '" << name << "'";
    return nullptr;
  }
  Diagnostics diagnostics;
  const YAML::Node node = params_yaml.empty() ? YAML::Node() : YAML::Load(params_yaml);
  const ParamSet params =
      validate_params(ConfigNode::detached(node, "params", diagnostics), info->schema(),
                      std::string(Interface::kStage) + " plugin '" + name + "'");
  if (diagnostics.has_errors()) {
    ADD_FAILURE() << diagnostics.to_string();
    return nullptr;
  }
  std::unique_ptr<Interface> plugin = Registry::instance().create<Interface>(name);
  context.instance = std::string("pipeline.") + Interface::kStage;
  context.plugin = name;
  plugin->configure(params, context);
  plugin->activate();
  return plugin;
}

}  // namespace pawprint::test
