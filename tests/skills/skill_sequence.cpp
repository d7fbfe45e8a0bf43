// SPDX-License-Identifier: Apache-2.0
// test_skill_sequence: a test-only behaviour that runs skills one after the other with their
// default parameters, moving on when one succeeds and finishing with the first other outcome.
// It lets the skills run end to end in the simulator independently of the state_machine plugin
// (which runs them from behaviors/reach_mark.yaml in the product). It emits state_entered /
// state_exited like a state machine, with the skill names as state names.
#include <memory>
#include <vector>

#include "pawprint/core/events.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint {
namespace {

class TestSkillSequence final : public Behavior {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.strings("skills", {}, "skill plugins to run in order");
    s.node("params",
           "per skill name: a map of number, number-list or string parameters overriding "
           "the defaults (not validated: test only)");
    return s;
  }
  static const char* description() { return "test only: run skills in sequence"; }

  BehaviorStatus tick(TickContext& ctx) override {
    if (current_ >= skills_.size()) return BehaviorStatus::succeeded;
    Skill& skill = *skills_[current_];
    if (!skill.active()) {
      skill.activate();
      entered_s_ = ctx.time_s;
      if (context().events) context().events->state_entered(names_[current_]);
    }
    SkillTick t{ctx, blackboard_, ctx.time_s - entered_s_};
    const SkillResult r = skill.tick(t);
    if (r.status == BehaviorStatus::running) return BehaviorStatus::running;
    skill.deactivate();
    if (context().events) context().events->state_exited(names_[current_], r.status);
    reason_ = r.reason;
    if (r.status != BehaviorStatus::succeeded) {
      outcome_ = r.outcome;
      return BehaviorStatus::failed;
    }
    if (++current_ < skills_.size()) return BehaviorStatus::running;
    outcome_ = "succeeded";
    return BehaviorStatus::succeeded;
  }
  std::string outcome() const override { return outcome_; }
  std::string reason() const override { return reason_; }
  const Blackboard* blackboard() const override { return &blackboard_; }

 protected:
  void on_configure(const ParamSet& p) override {
    for (const std::string& name : p.get_strings("skills")) {
      auto skill = Registry::instance().create<Skill>(name);
      PluginContext c = context();
      c.instance = context().instance + "." + name;
      c.plugin = name;
      ParamSet params = default_params(Registry::instance().find(Skill::kStage, name)->schema());
      if (p.has("params")) {
        for (const auto& kv : p.get_node("params")[name]) {
          const auto key = kv.first.as<std::string>();
          double number = 0.0;
          if (kv.second.IsSequence()) {
            params.set(key, kv.second.as<std::vector<double>>(), true);
          } else if (YAML::convert<double>::decode(kv.second, number)) {
            params.set(key, number, true);
          } else {
            params.set(key, kv.second.as<std::string>(), true);
          }
        }
      }
      skill->configure(params, c);
      skills_.push_back(std::move(skill));
      names_.push_back(name);
    }
  }

 private:
  std::vector<std::unique_ptr<Skill>> skills_;
  std::vector<std::string> names_;
  std::size_t current_ = 0;
  double entered_s_ = 0.0;
  Blackboard blackboard_;
  std::string outcome_, reason_;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::TestSkillSequence, "test_skill_sequence");
