// SPDX-License-Identifier: Apache-2.0
// A plugin library built for another plugin API version: loading it must fail and register
// nothing.
#include "pawprint/runtime/registry.hpp"

namespace {
class FromTheFuture final : public pawprint::Behavior {
 public:
  static pawprint::ParamSchema schema() { return {}; }
  static const char* description() { return "test library with a wrong API version"; }
  pawprint::BehaviorStatus tick(pawprint::TickContext&) override {
    return pawprint::BehaviorStatus::running;
  }

 protected:
  void on_configure(const pawprint::ParamSet&) override {}
};
}  // namespace

PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, FromTheFuture, "from_the_future");
extern "C" __attribute__((visibility("default"))) int pawprint_plugin_api_version() {
  return pawprint::kPluginApiVersion + 41;
}
