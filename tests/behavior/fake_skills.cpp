// SPDX-License-Identifier: Apache-2.0
#include "fake_skills.hpp"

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
  // Its counter's key is a parameter (visits_key), which static ports cannot name.
  static SkillPorts ports() { return SkillPorts().note("visits_key names an int it counts into"); }
  SkillResult tick(SkillTick& t) override {
    trace().push_back("tick " + state_of(*this));
    if (ticks_++ == 0 && !visits_key_.empty()) {
      const Key<int> visits_key(visits_key_);
      const int* visits = t.blackboard.find(visits_key);
      t.blackboard.set(visits_key, visits ? *visits + 1 : 1);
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
  static SkillPorts ports() { return {}; }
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

// Throws in tick, activate or deactivate (`in`); while active it holds a connection counting
// mark_seen into listener_calls, to show that a throwing skill still loses it.
class TestThrows final : public TracedSkill {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.choice("in", {"tick", "activate", "deactivate"}, "tick", "where to throw");
    return s;
  }
  static const char* description() { return "test double: throws on purpose"; }
  static SkillPorts ports() { return {}; }
  SkillResult tick(SkillTick&) override {
    if (in_ == "tick") throw std::runtime_error("tick exploded on purpose");
    return SkillResult::running();
  }

 protected:
  void on_configure(const ParamSet& p) override { in_ = p.get_string("in"); }
  void on_activate() override {
    TracedSkill::on_activate();
    int* calls = &listener_calls;
    hold(context().events->mark_seen.connect([calls](const Detection&) { ++*calls; }));
    if (in_ == "activate") throw std::runtime_error("activate exploded on purpose");
  }
  void on_deactivate() override {
    TracedSkill::on_deactivate();
    if (in_ == "deactivate") throw std::runtime_error("deactivate exploded on purpose");
  }

 private:
  std::string in_;
};

// Writes `value` to key::kValue and succeeds.
class TestWriter final : public Skill {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.integer("value", 7, "what to write").range(-1e9, 1e9);
    return s;
  }
  static const char* description() { return "test double: writes test.value"; }
  static SkillPorts ports() { return SkillPorts().writes(key::kValue, "the value parameter"); }
  SkillResult tick(SkillTick& t) override {
    t.blackboard.set(key::kValue, value_);
    return SkillResult::succeeded("wrote " + std::to_string(value_));
  }

 protected:
  void on_configure(const ParamSet& p) override { value_ = static_cast<int>(p.get_int("value")); }

 private:
  int value_ = 7;
};

// Reads key::kValue (required) and succeeds with it as the reason.
class TestReader final : public Skill {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: reads test.value"; }
  static SkillPorts ports() { return SkillPorts().reads(key::kValue, "the value to report"); }
  SkillResult tick(SkillTick& t) override {
    return SkillResult::succeeded("read " + std::to_string(t.blackboard.get(key::kValue)));
  }

 protected:
  void on_configure(const ParamSet&) override {}
};

// Declares test.value as a double (a type clash with test_writer's int).
class TestReaderDouble final : public Skill {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: reads test.value as a double"; }
  static SkillPorts ports() {
    return SkillPorts().may_read(Key<double>(key::kValue.name()), "the wrong type on purpose");
  }
  SkillResult tick(SkillTick&) override { return SkillResult::succeeded(); }

 protected:
  void on_configure(const ParamSet&) override {}
};

}  // namespace
}  // namespace pawprint::test

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestOutcome, "test_outcome");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestListener, "test_listener");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestThrows, "test_throws");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestWriter, "test_writer");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestReader, "test_reader");
PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::test::TestReaderDouble, "test_reader_double");
