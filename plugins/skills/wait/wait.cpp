// SPDX-License-Identifier: Apache-2.0
// wait: does nothing (commands no joint) and succeeds once the state has lasted duration_s.
// Outcome: succeeded.
#include <fmt/format.h>

#include "pawprint/runtime/registry.hpp"

namespace pawprint {
namespace {

class Wait final : public Skill {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.number("duration_s", 1.0, "succeed once the state has lasted this long").range(0.0, 1e6);
    return s;
  }
  static const char* description() {
    return "succeed after duration_s in the state, commanding nothing (outcome: succeeded)";
  }
  static SkillPorts ports() { return {}; }

  SkillResult tick(SkillTick& tick) override {
    // Scheduler time is a sum of periods: allow for rounding when duration_s is a multiple.
    if (tick.time_in_state_s + 1e-9 < duration_s_) return SkillResult::running();
    return SkillResult::succeeded(fmt::format("waited {} s", duration_s_));
  }

 protected:
  void on_configure(const ParamSet& p) override { duration_s_ = p.get_number("duration_s"); }

 private:
  double duration_s_ = 1.0;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::Wait, "wait");
