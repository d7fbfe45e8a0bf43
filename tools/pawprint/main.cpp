// SPDX-License-Identifier: Apache-2.0
// `pawprint`: the command-line entry point. Subcommands live in commands/, one file each.
#include <iostream>
#include <map>

#include "command.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::cli {
std::map<std::string, std::function<void(CLI::App&)>>& command_table();
}

int main(int argc, char** argv) {
  using namespace pawprint;
  CLI::App app{
      "pawprint: behaviours for the Sony AIBO ERS-7 (detect a floor mark, map it, reach it)"};
  app.set_version_flag("--version", std::string("pawprint ") + PAWPRINT_VERSION + " (plugin API " +
                                        std::to_string(kPluginApiVersion) + ")");
  app.require_subcommand(1);
  for (auto& [name, setup] : cli::command_table()) setup(app);
  try {
    Registry::instance().check();  // duplicate or badly named built-in plugins
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage errors are bad input, like config errors
  } catch (const cli::CommandExit& e) {
    if (!e.message.empty()) std::cerr << e.message << "\n";
    return e.code;
  } catch (const ConfigError& e) {
    std::cerr << e.diagnostics().to_string();
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pawprint: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
