// SPDX-License-Identifier: Apache-2.0
// `pawprint check CONFIG... [--json]`: validate configs; exit 0 if all are valid, 2 otherwise,
// printing every diagnostic as FILE:LINE:COL: error: key.path: message.
#include <iostream>

#include "command.hpp"
#include "pawprint/runtime/pipeline.hpp"

namespace {

struct Options {
  std::vector<std::string> files;
  bool json = false;
};

void run(const Options& o) {
  bool ok = true;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& file : o.files) {
    const pawprint::Diagnostics d = pawprint::check_config(file);
    ok = ok && !d.has_errors();
    if (o.json) {
      nlohmann::json items = nlohmann::json::array();
      for (const auto& item : d.items()) {
        items.push_back(
            {{"severity",
              item.severity == pawprint::Diagnostic::Severity::error ? "error" : "warning"},
             {"file", item.file},
             {"line", item.line},
             {"column", item.column},
             {"key", item.key_path},
             {"message", item.message}});
      }
      out.push_back({{"file", file}, {"valid", !d.has_errors()}, {"diagnostics", items}});
      continue;
    }
    std::cerr << d.to_string();
    if (!d.has_errors())
      std::cout << file << ": ok\n";
    else
      std::cerr << file << ": " << d.error_count() << " error(s)\n";
  }
  if (o.json) pawprint::cli::print_json(out);
  if (!ok) throw pawprint::cli::CommandExit{2, ""};
}

void setup(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("check", "Validate configuration files (exit 2 if invalid)");
  cmd->add_option("config", options->files, "Config files")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", options->json, "Machine-readable output");
  cmd->callback([options] { run(*options); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(check, setup);
