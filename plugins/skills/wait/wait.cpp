// SPDX-License-Identifier: Apache-2.0
// wait: does nothing (commands no joint) and succeeds once the state has lasted duration_s.
// Outcome: succeeded.
#include <fmt/format.h>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::wait {
namespace {

struct WaitSettings {
  double duration_s = 1.0;
};

class Wait final : public Skill {
 public:
  static SettingsSchema<WaitSettings> settings_schema() {
    SettingsSchema<WaitSettings> s;
    s.number("duration_s", &WaitSettings::duration_s, "succeed once the state has lasted this long")
        .range(0.0, 1e6);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "succeed after duration_s in the state, commanding nothing (outcome: succeeded)";
  }
  static SkillPorts ports() { return {}; }

  SkillResult tick(SkillTick& tick) override {
    // Scheduler time is a sum of periods: allow for rounding when duration_s is a multiple.
    if (tick.time_in_state_s + 1e-9 < settings_.duration_s) return SkillResult::running();
    return SkillResult::succeeded(fmt::format("waited {} s", settings_.duration_s));
  }

 protected:
  void on_configure(const ParamSet& p) override { settings_ = settings_schema().fill(p); }

 private:
  WaitSettings settings_;
};

}  // namespace
}  // namespace pawprint::wait

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::wait::Wait, "wait");
