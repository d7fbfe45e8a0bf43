// SPDX-License-Identifier: Apache-2.0
// Loading external plugin libraries: dlopen, one entry point, never dlclose.
#include "pawprint/runtime/plugin_library.hpp"

#include <dlfcn.h>

#include <map>

#include "pawprint/core/errors.hpp"

namespace pawprint {

std::vector<std::string> load_plugin_library(const std::filesystem::path& path) {
  // One result per canonical path: loading twice is a no-op (the library is never unloaded).
  static std::map<std::string, std::vector<std::string>> loaded;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw PluginLoadError("cannot load plugin library '" + path.string() + "': no such file");
  }
  const std::string key = std::filesystem::canonical(path, ec).string();
  if (auto it = loaded.find(key); it != loaded.end()) return it->second;

  Registry& registry = Registry::instance();
  // The library's PAWPRINT_REGISTER_PLUGIN objects run inside dlopen; staging keeps them out of
  // the registry until the API version has been checked.
  registry.begin_staging();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  std::vector<PluginInfo> staged = registry.end_staging();
  if (handle == nullptr) {
    const char* why = dlerror();
    throw PluginLoadError("cannot load plugin library '" + path.string() +
                          "': " + (why ? why : "unknown dlopen error"));
  }
  dlerror();
  void* symbol = dlsym(handle, PAWPRINT_PLUGIN_ENTRY_POINT);
  if (symbol == nullptr) {
    throw PluginLoadError("plugin library '" + path.string() + "' does not export " +
                          PAWPRINT_PLUGIN_ENTRY_POINT +
                          "(); add PAWPRINT_PLUGIN_LIBRARY() to one of its .cpp files");
  }
  using EntryPoint = int (*)();
  const int version = reinterpret_cast<EntryPoint>(symbol)();
  if (version != kPluginApiVersion) {
    throw PluginLoadError("plugin library '" + path.string() + "' was built for plugin API " +
                          std::to_string(version) + ", this pawprint has API " +
                          std::to_string(kPluginApiVersion) + "; rebuild it against this version");
  }
  std::vector<std::string> names;
  for (auto& info : staged) {
    info.source = path.string() + " (" + info.source + ")";
    names.push_back(info.stage + "/" + info.name);
  }
  registry.commit(std::move(staged));
  loaded[key] = names;
  return names;
}

}  // namespace pawprint
