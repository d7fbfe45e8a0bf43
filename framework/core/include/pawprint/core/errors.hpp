// SPDX-License-Identifier: Apache-2.0
// Exceptions are for configuration and programmer errors; expected run-time outcomes (no mark,
// target out of reach, no floor point) are statuses in the return values.
#pragma once

#include <stdexcept>
#include <string>

#include "pawprint/core/diagnostics.hpp"

namespace pawprint {

/// A configuration could not be loaded. Holds every diagnostic found.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(Diagnostics diagnostics)
      : std::runtime_error(diagnostics.to_string()), diagnostics_(std::move(diagnostics)) {}
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

/// A plugin failed in configure/activate or a stage call (wrapped into a fault event by the
/// scheduler).
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An external plugin library could not be loaded (names the path and the cause).
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The robot backend cannot continue (simulator error, lost connection).
class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pawprint
