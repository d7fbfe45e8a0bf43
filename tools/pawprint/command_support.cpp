// SPDX-License-Identifier: Apache-2.0
#include <iostream>
#include <map>

#include "command.hpp"

namespace pawprint::cli {

std::map<std::string, std::function<void(CLI::App&)>>& command_table() {
  static std::map<std::string, std::function<void(CLI::App&)>> table;
  return table;
}

bool register_command(const char* name, std::function<void(CLI::App&)> setup) {
  command_table()[name] = std::move(setup);
  return true;
}

void print_json(const nlohmann::json& value) { std::cout << value.dump(2) << "\n"; }

CLI::Option* add_head_option(CLI::App& cmd, std::vector<double>& head) {
  return cmd.add_option("--head", head, "Head TILT,PAN,NOD in radians")
      ->required()
      ->expected(3)
      ->delimiter(',');
}

}  // namespace pawprint::cli
