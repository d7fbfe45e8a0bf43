// SPDX-License-Identifier: Apache-2.0
// A plugin library that forgot PAWPRINT_PLUGIN_LIBRARY(): loading it must fail clearly.
#include "pawprint/runtime/registry.hpp"

namespace {
class Forgetful final : public pawprint::Behavior {
 public:
  static pawprint::ParamSchema schema() { return {}; }
  static const char* description() { return "test library without an entry point"; }
  pawprint::BehaviorStatus tick(pawprint::TickContext&) override {
    return pawprint::BehaviorStatus::running;
  }

 protected:
  void on_configure(const pawprint::ParamSet&) override {}
};
}  // namespace

PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, Forgetful, "forgetful");
