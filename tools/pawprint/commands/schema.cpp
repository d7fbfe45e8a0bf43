// SPDX-License-Identifier: Apache-2.0
// `pawprint schema NAME [--stage S] [--json]` and `pawprint schema --all --markdown`.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/runtime/schema_docs.hpp"

namespace {

struct Options {
  std::string name;
  std::string stage;
  bool json = false;
  bool all = false;
  bool markdown = false;
};

void print_text(const pawprint::PluginInfo& info) {
  std::cout << info.name << " (" << info.stage << "): " << info.description << "\n";
  const auto schema = info.schema();
  if (schema.specs().empty()) std::cout << "  no parameters\n";
  for (const auto& spec : schema.specs()) {
    std::cout << fmt::format("  {:<24} {:<12} default {:<14} {}\n    {}\n", spec.key,
                             pawprint::param_type_name(spec.type), spec.default_text(),
                             spec.expectation(), spec.description);
  }
  if (info.stage != pawprint::Skill::kStage) return;
  const pawprint::SkillPorts ports = info.ports();
  std::cout << "  blackboard" << (ports.note().empty() ? "" : " (" + ports.note() + ")")
            << (ports.empty() ? (ports.note().empty() ? ": no keys\n" : "\n") : ":\n");
  for (const auto& p : ports.list()) {
    const bool read = p.access == pawprint::PortAccess::read;
    std::cout << fmt::format(
        "  {:<9} {:<24} {}\n    {}\n",
        read ? (p.required ? "reads" : "may read") : (p.required ? "writes" : "may write"), p.key,
        p.type, p.description);
  }
}

void run(const Options& o) {
  using pawprint::Registry;
  if (o.all) {
    if (o.markdown) {
      std::cout << pawprint::config_reference_markdown();
      return;
    }
    nlohmann::json out = nlohmann::json::array();
    for (const auto* info : Registry::instance().list(o.stage)) {
      if (o.json) {
        out.push_back(pawprint::schema_json(*info));
      } else {
        print_text(*info);
      }
    }
    if (o.json) pawprint::cli::print_json(out);
    return;
  }
  if (o.name.empty())
    throw pawprint::cli::CommandExit{2, "pawprint schema: give a plugin NAME or --all"};
  std::vector<const pawprint::PluginInfo*> matches;
  for (const auto* info : Registry::instance().find_any_stage(o.name)) {
    if (o.stage.empty() || info->stage == o.stage) matches.push_back(info);
  }
  if (matches.empty()) {
    std::vector<std::string> names;
    for (const auto* info : Registry::instance().list(o.stage)) names.push_back(info->name);
    std::string message = "pawprint schema: no plugin named '" + o.name + "'";
    const std::string suggestion = pawprint::closest_match(o.name, names);
    if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
    message += "; registered: " + pawprint::join(names);
    throw pawprint::cli::CommandExit{2, message};
  }
  if (matches.size() > 1) {
    std::vector<std::string> stages;
    for (const auto* m : matches) stages.push_back(m->stage);
    throw pawprint::cli::CommandExit{2, "pawprint schema: '" + o.name + "' exists in stages " +
                                            pawprint::join(stages) + "; add --stage"};
  }
  if (o.json) {
    pawprint::cli::print_json(pawprint::schema_json(*matches.front()));
  } else if (o.markdown) {
    std::cout << pawprint::schema_markdown(*matches.front());
  } else {
    print_text(*matches.front());
  }
}

void setup(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("schema", "Show a plugin's parameters (types, defaults, ranges)");
  cmd->add_option("name", options->name, "Registered plugin name");
  cmd->add_option("--stage", options->stage, "Stage, when the name exists in several");
  cmd->add_flag("--all", options->all, "Every plugin");
  cmd->add_flag("--markdown", options->markdown, "Markdown (with --all: docs/config_reference.md)");
  cmd->add_flag("--json", options->json, "Machine-readable output");
  cmd->callback([options] { run(*options); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(schema, setup);
