// SPDX-License-Identifier: Apache-2.0
#include "test_skills.hpp"

#include "pawprint/core/events.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::test {

std::vector<std::string>& trace() {
  static std::vector<std::string> lines;
  return lines;
}
int listener_calls = 0;

namespace {

// The state a skill runs in: the last part of its instance ("behavior/search" → "search").
std::string state_of(const Plugin& p) {
  const std::string& instance = p.context().instance;
  return instance.substr(instance.rfind('/') + 1);
}

class TracedSkill : public Skill {
 protected:
  void on_activate() override { trace().push_back("activate " + state_of(*this)); }
  void on_deactivate() override { trace().push_back("deactivate " + state_of(*this)); }
};

class TestOutcome final : public TracedSkill {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.string("outcome", "succeeded", "the outcome word to finish with");
    s.integer("after_ticks", 1, "finish on this tick of a visit (0: never)").range(0, 1e9);
    s.string("reason", "", "the reason to finish with");
    s.string("visits_key", "", "blackboard int to add 1 to on each visit");
    return s;
  }
  static const char* description() { return "test double: finishes with a given outcome"; }
  SkillResult tick(SkillTick& t) override {
    trace().push_back("tick " + state_of(*this));
    if (ticks_++ == 0 && !visits_key_.empty()) {
      const int* visits = t.blackboard.find<int>(visits_key_);
      t.blackboard.set(visits_key_, visits ? *visits + 1 : 1);
    }
    if (after_ticks_ == 0 || ticks_ < after_ticks_) return SkillResult::running();
    if (outcome_ == "succeeded") return SkillResult::succeeded(reason_);
    return SkillResult::failed(outcome_, reason_);
  }

 protected:
  void on_configure(const ParamSet& p) override {
    outcome_ = p.get_string("outcome");
    after_ticks_ = p.get_int("after_ticks");
    reason_ = p.get_string("reason");
    visits_key_ = p.get_string("visits_key");
  }
  void on_activate() override {
    TracedSkill::on_activate();
    ticks_ = 0;
  }

 private:
  std::string outcome_, reason_, visits_key_;
  std::int64_t after_ticks_ = 1, ticks_ = 0;
};

class TestListener final : public TracedSkill {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: counts mark_seen while active"; }
  SkillResult tick(SkillTick&) override { return SkillResult::running(); }

 protected:
  void on_configure(const ParamSet&) override {}
  void on_activate() override {
    TracedSkill::on_activate();
    // (A capturing lambda: GCC 12 warns falsely about copying an empty one into boost::function.)
    int* calls = &listener_calls;
    hold(context().events->mark_seen.connect([calls](const Detection&) { ++*calls; }));
  }
};

class TestThrows final : public TracedSkill {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: tick() throws"; }
  SkillResult tick(SkillTick&) override { throw std::runtime_error("skill exploded on purpose"); }

 protected:
  void on_configure(const ParamSet&) override {}
};

}  // namespace
}  // namespace pawprint::test

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestOutcome, "test_outcome");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestListener, "test_listener");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestThrows, "test_throws");
