// SPDX-License-Identifier: Apache-2.0
// External (out-of-tree) plugins: a shared library whose plugins use PAWPRINT_REGISTER_PLUGIN as
// usual, plus PAWPRINT_PLUGIN_LIBRARY() in exactly one of its .cpp files. A config loads it with
//   plugins: { load: [path/to/libmy_plugin.so] }
// Libraries are never unloaded (their code may still be connected to signals).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pawprint/runtime/registry.hpp"

/// The one exported entry point: returns the plugin API version the library was built against.
#define PAWPRINT_PLUGIN_ENTRY_POINT "pawprint_plugin_api_version"
#define PAWPRINT_PLUGIN_LIBRARY()                                                       \
  extern "C" __attribute__((visibility("default"))) int pawprint_plugin_api_version() { \
    return ::pawprint::kPluginApiVersion;                                               \
  }                                                                                     \
  static_assert(true, "")

namespace pawprint {

/// Loads an external plugin library and registers its plugins. Returns "stage/name" of each.
/// Throws PluginLoadError naming the path and the cause: file missing, not loadable (dlerror),
/// no entry point, API version mismatch, or a plugin name already registered (naming both
/// sources). Loading the same path twice is a no-op that returns the first result.
std::vector<std::string> load_plugin_library(const std::filesystem::path& path);

}  // namespace pawprint
