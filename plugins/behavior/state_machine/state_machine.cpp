// SPDX-License-Identifier: Apache-2.0
// state_machine: a behaviour whose states each run one skill and whose transitions fire on the
// skill's outcome, on events or on a timeout, all declared in a YAML definition
// (behaviors/*.yaml; format in docs/behaviors.md). The `state_machine` skill is the same machine
// as one state of another; it shares its parent's blackboard.
#include <memory>

#include "machine.hpp"
#include "nested.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::state_machine {
namespace {

std::unique_ptr<Machine> build_machine(const ParamSet& params, const PluginContext& context,
                                       const std::string& prefix, bool top_level) {
  Diagnostics diagnostics;
  auto definition =
      load_definition(machine_schema(top_level).fill(params).definition, diagnostics, top_level);
  if (!definition) throw ConfigError(diagnostics);
  return std::make_unique<Machine>(std::move(*definition), context, prefix);
}

class StateMachineBehavior final : public Behavior {
 public:
  static ParamSchema schema() { return machine_schema(true).schema(); }
  static const char* description() {
    return "runs the state machine of a behaviour definition (states running skills, "
           "transitions on outcomes, events and timeouts)";
  }

  BehaviorStatus tick(TickContext& context) override {
    return machine_->tick(context, blackboard_).status;
  }
  std::string outcome() const override {
    return machine_ && machine_->finished() ? machine_->result().outcome : std::string();
  }
  std::string reason() const override {
    return machine_ && machine_->finished() ? machine_->result().reason : std::string();
  }
  const Blackboard* blackboard() const override { return &blackboard_; }

 protected:
  void on_configure(const ParamSet& params) override {
    machine_ = build_machine(params, context(), "", true);
  }
  void on_activate() override {
    blackboard_.clear();  // every run starts from nothing
    for (auto& connection : machine_->start()) hold(connection);
  }
  void on_deactivate() override { machine_->stop(); }

 private:
  Blackboard blackboard_;
  std::unique_ptr<Machine> machine_;
};

class StateMachineSkill final : public Skill, public NestedMachine {
 public:
  static ParamSchema schema() { return machine_schema(false).schema(); }
  static const char* description() {
    return "a nested state machine (same definition format); finishes with the outcome word of "
           "its `finish:`; shares the parent's blackboard";
  }
  static SkillPorts ports() {
    return SkillPorts().note(
        "those of its definition's states: the keys they write, and the keys they read that no "
        "earlier state of the nested machine writes (checked when the outermost machine loads)");
  }

  SkillResult tick(SkillTick& tick) override { return machine_->tick(tick.tick, tick.blackboard); }
  void set_state_prefix(std::string prefix) override { prefix_ = std::move(prefix); }

 protected:
  void on_configure(const ParamSet& params) override {
    machine_ = build_machine(params, context(), prefix_, false);
  }
  void on_activate() override {
    for (auto& connection : machine_->start()) hold(connection);
  }
  void on_deactivate() override { machine_->stop(); }

 private:
  std::string prefix_;
  std::unique_ptr<Machine> machine_;
};

}  // namespace
}  // namespace pawprint::state_machine

PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::state_machine::StateMachineBehavior,
                         "state_machine");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::state_machine::StateMachineSkill,
                         "state_machine");
