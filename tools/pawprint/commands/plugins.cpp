// SPDX-License-Identifier: Apache-2.0
// `pawprint plugins [--stage S] [--json]`: the registered plugins by stage.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/runtime/plugin_library.hpp"
#include "pawprint/runtime/registry.hpp"

namespace {

struct Options {
  std::string stage;
  bool json = false;
  std::vector<std::string> load;
};

void run(const Options& o) {
  using pawprint::Registry;
  const auto& stages = Registry::stages();
  if (!o.stage.empty() && std::find(stages.begin(), stages.end(), o.stage) == stages.end()) {
    throw pawprint::cli::CommandExit{
        2, "pawprint plugins: unknown stage '" + o.stage + "'; stages: " + pawprint::join(stages)};
  }
  for (const auto& library : o.load) pawprint::load_plugin_library(library);
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& stage : stages) {
    if (!o.stage.empty() && stage != o.stage) continue;
    nlohmann::json list = nlohmann::json::array();
    const auto plugins = Registry::instance().list(stage);
    for (const auto* p : plugins) {
      list.push_back({{"name", p->name}, {"description", p->description}, {"source", p->source}});
    }
    out[stage] = list;
    if (o.json) continue;
    std::cout << stage << ":\n";
    if (plugins.empty()) std::cout << "  (none yet)\n";
    for (const auto* p : plugins) {
      std::cout << fmt::format("  {:<16} {}\n", p->name, p->description);
    }
  }
  if (o.json) pawprint::cli::print_json(out);
}

void setup(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("plugins", "List the registered plugins by stage");
  cmd->add_option("--stage", options->stage,
                  "Only this stage (" + pawprint::join(pawprint::Registry::stages()) + ")");
  cmd->add_option("--load", options->load, "Also load these external plugin libraries (.so)");
  cmd->add_flag("--json", options->json, "Machine-readable output");
  cmd->callback([options] { run(*options); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(plugins, setup);
