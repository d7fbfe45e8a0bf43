// SPDX-License-Identifier: Apache-2.0
// A plugin library that registers a name the built-ins already use: loading it must fail,
// naming both sources.
#include "pawprint/runtime/plugin_library.hpp"

namespace {
class Impostor final : public pawprint::Behavior {
 public:
  static pawprint::ParamSchema schema() { return {}; }
  static const char* description() { return "test library reusing hold_posture"; }
  pawprint::BehaviorStatus tick(pawprint::TickContext&) override {
    return pawprint::BehaviorStatus::running;
  }

 protected:
  void on_configure(const pawprint::ParamSet&) override {}
};
}  // namespace

PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, Impostor, "hold_posture");
PAWPRINT_PLUGIN_LIBRARY();
