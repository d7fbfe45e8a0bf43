// SPDX-License-Identifier: Apache-2.0
// The base of every plugin, whatever its stage. Lifecycle, driven by the framework:
//   construct (factory, no arguments) → configure(params, context) → activate() → stage calls →
//   deactivate() → destroy.
// A plugin touches the rest of the system only through its PluginContext and its stage calls.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <boost/signals2/connection.hpp>

#include "pawprint/core/params.hpp"

namespace pawprint {

class EventBus;
class Clock;
class RobotModel;  // pawprint/kinematics/robot_model.hpp

/// What the framework gives a plugin at configure time.
struct PluginContext {
  std::string instance;  ///< where it sits in the config, e.g. "pipeline.detection", "left_front"
  std::string plugin;    ///< its registered name, e.g. "color_mask"
  EventBus* events = nullptr;  ///< never null when built by the loader; may be null in unit tests
  const Clock* clock = nullptr;
  std::filesystem::path config_dir;  ///< folder of the config file (relative paths start here)
  /// The robot description (configs/robots/*.yaml), if the config names one; else null.
  std::shared_ptr<const RobotModel> robot;
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  Plugin() = default;
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  /// Stores the context and calls on_configure. Called once, with validated parameters.
  /// Throws PluginError (or ConfigError) if the plugin cannot work with these parameters.
  void configure(const ParamSet& params, PluginContext context);
  /// Calls on_activate. Stage calls are made only while active.
  void activate();
  /// Calls on_deactivate, then disconnects every connection passed to hold().
  void deactivate();
  bool active() const { return active_; }
  const PluginContext& context() const { return context_; }

 protected:
  virtual void on_configure(const ParamSet& params) = 0;
  virtual void on_activate() {}
  virtual void on_deactivate() {}
  /// Keeps an event connection until deactivate(), which disconnects it.
  void hold(boost::signals2::connection connection);

 private:
  PluginContext context_;
  std::vector<boost::signals2::scoped_connection> connections_;
  bool active_ = false;
};

}  // namespace pawprint
