// SPDX-License-Identifier: Apache-2.0
#include <iostream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "command.hpp"
#include "pawprint/core/errors.hpp"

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

std::unique_ptr<Pipeline> load_pipeline_or_exit(const std::string& config, const Clock& clock) {
  try {
    return load_pipeline(config, clock);
  } catch (const ConfigError& e) {
    throw CommandExit{2, e.diagnostics().to_string() + config + ": " +
                             std::to_string(e.diagnostics().error_count()) + " error(s)"};
  }
}

std::shared_ptr<const RobotModel> robot_or_exit(const Pipeline& pipeline,
                                                const std::string& config) {
  auto robot = pipeline.robot();
  if (!robot) throw CommandExit{2, config + ": the config needs robot: { description: ... }"};
  return robot;
}

JointVector posture_with_head(const RobotModel& robot, const std::string& posture,
                              const std::vector<double>& head) {
  JointVector joints;
  try {
    joints = posture.empty() ? robot.default_posture() : robot.posture(posture);
  } catch (const std::out_of_range& e) {
    throw CommandExit{2, e.what()};
  }
  const HeadAngles angles{head.at(0), head.at(1), head.at(2)};
  const std::pair<JointId, double> parts[] = {{JointId::head_tilt, angles.tilt_rad},
                                              {JointId::head_pan, angles.pan_rad},
                                              {JointId::head_nod, angles.nod_rad}};
  for (const auto& [joint, q] : parts) {
    if (!robot.limits(joint).contains(q)) {
      throw CommandExit{2,
                        fmt::format("--head: {} = {} rad is outside [{}, {}]", joint_name(joint), q,
                                    robot.limits(joint).min_rad, robot.limits(joint).max_rad)};
    }
  }
  set_head_angles(joints, angles);
  return joints;
}

}  // namespace pawprint::cli
