// SPDX-License-Identifier: Apache-2.0
// The state_machine behaviour: transitions, events, timeouts, nesting, the blackboard, faults, and
// the load-time checks of a definition. Definitions are written into a fresh folder per test; the
// behaviour is ticked by hand (period 0.1 s, t = tick * 0.1) except where the real scheduler's
// mark events are the point.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "fake_skills.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/core/events.hpp"
#include "pawprint/core/skill.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/runtime/scheduler.hpp"
#include "pawprint/state_machine/definition.hpp"
#include "tool_run.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;

constexpr double kPeriod_s = 0.1;

// The counters the test_outcome states below count into (their visits_key).
const Key<int> kVisits{"visits"}, kLocateVisits{"locate_visits"}, kRetries{"retries"},
    kXVisits{"x_visits"};

class StateMachine : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / fmt::format("pawprint_sm_{}_{}", getpid(), info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    test::trace().clear();
    test::listener_calls = 0;
  }
  void TearDown() override {
    pipeline_.reset();
    fs::remove_all(dir_);
  }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
  }
  std::string config_text(const std::string& definition) const {
    return "schema_version: 1\nbehavior:\n  plugin: state_machine\n  params: { definition: " +
           definition + " }\n";
  }
  std::string config_label() const { return (dir_ / "config.yaml").string(); }

  // Loads a pipeline whose behaviour runs `definition` (written as main.yaml), activates it, and
  // records state events into test::trace() next to the skills' own lines.
  void load(const std::string& definition) {
    write("main.yaml", definition);
    load_file("main.yaml");
  }
  void load_file(const std::string& relative) {
    pipeline_ = load_pipeline_text(config_text(relative), config_label(), clock_);
    EventBus& events = pipeline_->events();
    connections_.emplace_back(events.state_entered.connect(
        [](const std::string& s) { test::trace().push_back("entered " + s); }));
    connections_.emplace_back(
        events.state_exited.connect([](const std::string& s, BehaviorStatus status) {
          test::trace().push_back("exited " + s + " " + std::string(behavior_status_name(status)));
        }));
    pipeline_->activate();
  }

  BehaviorStatus step() {
    JointCommandBuilder command;
    TickContext context{tick_,       static_cast<double>(tick_) * kPeriod_s,
                        kPeriod_s,   sensors_,
                        perception_, command,
                        *pipeline_};
    ++tick_;
    return behavior().tick(context);
  }
  // Ticks until the behaviour finishes (at most `max_ticks`).
  BehaviorStatus run(int max_ticks = 100) {
    BehaviorStatus s = BehaviorStatus::running;
    for (int i = 0; i < max_ticks && s == BehaviorStatus::running; ++i) s = step();
    return s;
  }
  Behavior& behavior() { return *pipeline_->behavior(); }

  // Only the state events of the trace.
  static std::vector<std::string> state_events() {
    std::vector<std::string> out;
    for (const auto& line : test::trace()) {
      if (line.rfind("entered ", 0) == 0 || line.rfind("exited ", 0) == 0) out.push_back(line);
    }
    return out;
  }

  fs::path dir_;
  SimClock clock_;
  std::unique_ptr<Pipeline> pipeline_;
  std::vector<boost::signals2::scoped_connection> connections_;
  std::uint64_t tick_ = 0;
  SensorSnapshot sensors_;
  Perception perception_;
};

using Events = std::vector<std::string>;

TEST_F(StateMachine, FirstMatchingTransitionWinsInDeclarationOrder) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    transitions:
      - { on: succeeded, to: b }
      - { on: succeeded, to: c }
  - name: b
    skill: test_outcome
    params: { outcome: not_found }
    transitions:
      - { on: failed, finish: first }
      - { on: not_found, finish: second }
  - name: c
    skill: test_outcome
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 2u);
  EXPECT_EQ(behavior().outcome(), "first");
  EXPECT_EQ(state_events(),
            (Events{"entered a", "exited a succeeded", "entered b", "exited b failed"}));
}

TEST_F(StateMachine, OutcomeWordsMatchExactlyAndFailedCatchesTheRest) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { outcome: not_found }
    transitions:
      - { on: unreachable, finish: wrong }
      - { on: not_found, to: b }
      - { on: failed, finish: wrong }
  - name: b
    skill: test_outcome
    params: { outcome: weird, reason: "nothing made sense" }
    transitions:
      - { on: not_found, finish: wrong }
      - { on: succeeded, finish: wrong }
      - { on: failed, finish: generic }
)");
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(behavior().outcome(), "generic");
  EXPECT_EQ(behavior().reason(), "nothing made sense");
  EXPECT_EQ(state_events(),
            (Events{"entered a", "exited a failed", "entered b", "exited b failed"}));
}

TEST_F(StateMachine, FinishSucceededIsASucceededBehaviourWithTheSkillsReason) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { after_ticks: 3, reason: "all done" }
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  EXPECT_EQ(behavior().outcome(), "");  // nothing while running
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(tick_, 3u);
  EXPECT_EQ(behavior().outcome(), "succeeded");
  EXPECT_EQ(behavior().reason(), "all done");
  // Finished means finished: further ticks change nothing and tick no skill.
  const std::size_t lines = test::trace().size();
  EXPECT_EQ(step(), BehaviorStatus::succeeded);
  EXPECT_EQ(test::trace().size(), lines);
}

TEST_F(StateMachine, TimeoutFiresOnTheFirstTickPastIt) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { after_ticks: 0 }
    timeout_s: 0.35
    transitions:
      - { on: succeeded, finish: succeeded }
      - { on: timeout, finish: too_slow }
)");
  // Entered at t = 0; time in state 0.1 k at tick k, first >= 0.35 at k = 4.
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 5u);
  EXPECT_EQ(behavior().outcome(), "too_slow");
  EXPECT_EQ(behavior().reason(), "state 'a' left after 0.400 s (on: timeout)");
  EXPECT_EQ(state_events(), (Events{"entered a", "exited a running"}));
}

TEST_F(StateMachine, TimeoutOfALaterStateCountsFromItsEntry) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { after_ticks: 2 }
    transitions: [{ on: succeeded, to: b }]
  - name: b
    skill: test_outcome
    params: { after_ticks: 0 }
    timeout_s: 0.3
    transitions: [{ on: timeout, finish: too_slow }]
)");
  // a finishes on tick 1 (t = 0.1) and b is entered then; b times out at t >= 0.4: tick 4.
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 5u);
  EXPECT_EQ(behavior().outcome(), "too_slow");
}

TEST_F(StateMachine, TimeoutWithoutATransitionFailsTheBehaviour) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { after_ticks: 0 }
    timeout_s: 0.2
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 3u);
  EXPECT_EQ(behavior().outcome(), "timed_out");
  EXPECT_EQ(behavior().reason(),
            "state 'a' timed out after 0.2 s and has no `on: timeout` transition");
}

TEST_F(StateMachine, EventsSinceTheLastTickFireTransitionsAndAreNotReplayed) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { after_ticks: 0 }
    transitions: [{ event: mark_lost, to: b }]
  - name: b
    skill: test_outcome
    params: { after_ticks: 0 }
    transitions: [{ event: mark_seen, finish: seen_again }]
)");
  EventBus& events = pipeline_->events();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(step(), BehaviorStatus::running);
  events.mark_seen(Detection{});  // a has no transition for it
  EXPECT_EQ(step(), BehaviorStatus::running);
  EXPECT_EQ(state_events(), (Events{"entered a"}));
  events.mark_lost();
  EXPECT_EQ(step(), BehaviorStatus::running);
  EXPECT_EQ(state_events(), (Events{"entered a", "exited a running", "entered b"}));
  // The mark_seen of tick 3 was consumed then; b does not see it.
  EXPECT_EQ(step(), BehaviorStatus::running);
  events.mark_seen(Detection{});
  EXPECT_EQ(step(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 7u);
  EXPECT_EQ(behavior().outcome(), "seen_again");
}

TEST_F(StateMachine, EnteringAndLeavingActivateAndDeactivateAroundTheEvents) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { after_ticks: 2 }
    transitions: [{ on: succeeded, to: b }]
  - name: b
    skill: test_outcome
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(test::trace(), (Events{"activate a", "entered a", "tick a", "tick a", "deactivate a",
                                   "exited a succeeded", "activate b", "entered b", "tick b",
                                   "deactivate b", "exited b succeeded"}));
  EXPECT_EQ(behavior().reason(), "state 'b' finished with outcome 'succeeded'");
}

TEST_F(StateMachine, LeavingAStateDropsItsSkillsConnections) {
  load(R"(schema_version: 1
initial: listen
states:
  - name: listen
    skill: test_listener
    transitions: [{ event: mark_lost, to: elsewhere }]
  - name: elsewhere
    skill: test_outcome
    params: { after_ticks: 0 }
    transitions: [{ event: mark_lost, to: listen }]
)");
  EventBus& events = pipeline_->events();
  step();
  events.mark_seen(Detection{});
  EXPECT_EQ(test::listener_calls, 1);
  events.mark_lost();
  step();  // leaves `listen`
  events.mark_seen(Detection{});
  events.mark_seen(Detection{});
  EXPECT_EQ(test::listener_calls, 1);
  events.mark_lost();
  step();  // back in `listen`: connected again
  events.mark_seen(Detection{});
  EXPECT_EQ(test::listener_calls, 2);
  pipeline_->deactivate();  // leaving through deactivation drops it too
  events.mark_seen(Detection{});
  EXPECT_EQ(test::listener_calls, 2);
  EXPECT_EQ(state_events().back(), "exited listen running");
}

TEST_F(StateMachine, NestedMachineRunsAsOneStateAndSharesTheBlackboard) {
  write("behaviors/inner.yaml", R"(schema_version: 1
initial: x
states:
  - name: x
    skill: test_outcome
    params: { visits_key: visits }
    transitions: [{ on: succeeded, to: y }]
  - name: y
    skill: test_outcome
    params: { outcome: found, reason: "saw it" }
    transitions: [{ on: found, finish: found_it }]
)");
  // inner.yaml is named relative to main.yaml's folder, not the config's.
  write("behaviors/main.yaml", R"(schema_version: 1
initial: prepare
states:
  - name: prepare
    skill: test_outcome
    params: { visits_key: visits }
    transitions: [{ on: succeeded, to: inner }]
  - name: inner
    skill: state_machine
    params: { definition: inner.yaml }
    transitions:
      - { on: found_it, to: done }
      - { on: failed, finish: inner_failed }
  - name: done
    skill: test_outcome
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  load_file("behaviors/main.yaml");
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(tick_, 4u);
  EXPECT_EQ(
      state_events(),
      (Events{"entered prepare", "exited prepare succeeded", "entered inner", "entered inner/x",
              "exited inner/x succeeded", "entered inner/y", "exited inner/y failed",
              "exited inner failed", "entered done", "exited done succeeded"}));
  // `prepare` and the nested `x` both counted into the one blackboard.
  ASSERT_NE(behavior().blackboard(), nullptr);
  EXPECT_EQ(behavior().blackboard()->get(kVisits), 2);
}

TEST_F(StateMachine, BlackboardIsSharedByTheStatesAndClearedOnReactivation) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { visits_key: visits }
    transitions: [{ on: succeeded, to: b }]
  - name: b
    skill: test_outcome
    params: { visits_key: visits }
    transitions: [{ on: succeeded, to: c }]
  - name: c
    skill: test_outcome
    params: { visits_key: visits }
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(behavior().blackboard()->get(kVisits), 3);
  const Events first = state_events();
  pipeline_->deactivate();
  pipeline_->activate();
  EXPECT_FALSE(behavior().blackboard()->has(kVisits));
  EXPECT_EQ(behavior().outcome(), "");
  test::trace().clear();
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(state_events(), first);  // starts over from the initial state
  EXPECT_EQ(behavior().blackboard()->get(kVisits), 3);
}

// --- max_visits / after_max_visits --------------------------------------------------------------

// The loop of behaviors/reach_mark.yaml: locate keeps losing the mark, search keeps finding it.
constexpr const char* kLocateLoop = R"(schema_version: 1
initial: locate
states:
  - name: locate
    skill: test_outcome
    params: { outcome: lost, reason: "mark lost", visits_key: locate_visits }
    max_visits: 3
    after_max_visits: { finish: lost }
    transitions: [{ on: lost, to: search }]
  - name: search
    skill: test_outcome
    params: { reason: "mark seen" }
    transitions: [{ on: succeeded, to: locate }]
)";

const Events kLocateLoopEvents{
    "entered locate", "exited locate failed", "entered search", "exited search succeeded",
    "entered locate", "exited locate failed", "entered search", "exited search succeeded",
    "entered locate", "exited locate failed", "entered search", "exited search succeeded"};

TEST_F(StateMachine, MaxVisitsEndsALoopAfterExactlyThatManyVisits) {
  load(kLocateLoop);
  // locate on ticks 0, 2, 4; search on 1, 3, 5; the 4th entry of locate (tick 5) finishes.
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 6u);
  EXPECT_EQ(behavior().outcome(), "lost");
  EXPECT_EQ(behavior().reason(), "state 'locate' entered 3 times (max_visits); last: mark seen");
  EXPECT_EQ(behavior().blackboard()->get(kLocateVisits), 3);
  EXPECT_EQ(state_events(), kLocateLoopEvents);  // locate is not entered a 4th time
}

TEST_F(StateMachine, VisitCountsStartOverWhenTheBehaviourIsActivatedAgain) {
  load(kLocateLoop);
  EXPECT_EQ(run(), BehaviorStatus::failed);
  pipeline_->deactivate();
  test::trace().clear();
  pipeline_->activate();
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 12u);
  EXPECT_EQ(behavior().outcome(), "lost");
  EXPECT_EQ(behavior().blackboard()->get(kLocateVisits), 3);
  EXPECT_EQ(state_events(), kLocateLoopEvents);
}

TEST_F(StateMachine, AfterMaxVisitsToAStateEntersThatStateInstead) {
  load(R"(schema_version: 1
initial: retry
states:
  - name: retry
    skill: test_outcome
    params: { outcome: missed, visits_key: retries }
    max_visits: 2
    after_max_visits: { to: fallback }
    transitions: [{ on: missed, to: retry }]
  - name: fallback
    skill: test_outcome
    params: { reason: "fell back" }
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  EXPECT_TRUE(pipeline_->warnings().empty());  // fallback is reached through after_max_visits
  // retry on ticks 0 and 1 (a transition to itself is a visit), fallback on tick 2.
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(tick_, 3u);
  EXPECT_EQ(behavior().outcome(), "succeeded");
  EXPECT_EQ(behavior().reason(), "fell back");
  EXPECT_EQ(behavior().blackboard()->get(kRetries), 2);
  EXPECT_EQ(state_events(),
            (Events{"entered retry", "exited retry failed", "entered retry", "exited retry failed",
                    "entered fallback", "exited fallback succeeded"}));
}

TEST_F(StateMachine, ACycleOfUsedUpStatesFinishesInsteadOfSpinning) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_outcome
    params: { reason: "a done" }
    max_visits: 1
    after_max_visits: { to: b }
    transitions: [{ on: succeeded, to: b }]
  - name: b
    skill: test_outcome
    params: { reason: "b done" }
    max_visits: 1
    after_max_visits: { to: a }
    transitions: [{ on: succeeded, to: a }]
)");
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(tick_, 2u);
  EXPECT_EQ(behavior().outcome(), "no_transition");
  EXPECT_EQ(behavior().reason(),
            "after_max_visits cycle: state 'a' entered 1 time (max_visits), then state 'b' "
            "entered 1 time (max_visits), then 'a' again; last: b done");
  EXPECT_EQ(state_events(),
            (Events{"entered a", "exited a succeeded", "entered b", "exited b succeeded"}));
}

// A nested machine starts over (visit counts too) each time its state is entered; its
// after_max_visits word is one a parent's `on:` may name.
TEST_F(StateMachine, NestedMachineVisitCountsStartOverOnEachEntry) {
  write("inner.yaml", R"(schema_version: 1
initial: x
states:
  - name: x
    skill: test_outcome
    params: { outcome: again, visits_key: x_visits }
    max_visits: 2
    after_max_visits: { finish: tired }
    transitions: [{ on: again, to: x }]
)");
  load(R"(schema_version: 1
initial: inner
states:
  - name: inner
    skill: state_machine
    params: { definition: inner.yaml }
    max_visits: 2
    after_max_visits: { finish: succeeded }
    transitions: [{ on: tired, to: inner }]
)");
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(tick_, 4u);
  EXPECT_EQ(behavior().outcome(), "succeeded");
  EXPECT_EQ(behavior().reason(),
            "state 'inner' entered 2 times (max_visits); last: state 'inner/x' entered 2 times "
            "(max_visits); last: state 'inner/x' finished with outcome 'again'");
  EXPECT_EQ(behavior().blackboard()->get(kXVisits), 4);
}

TEST_F(StateMachine, FinishingWithoutATransitionIsAFailureThatSaysSo) {
  load(R"(schema_version: 1
initial: locate
states:
  - name: locate
    skill: test_outcome
    params: { outcome: x }
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  EXPECT_EQ(run(), BehaviorStatus::failed);
  EXPECT_EQ(behavior().outcome(), "no_transition");
  EXPECT_EQ(behavior().reason(),
            "state 'locate' finished with outcome 'x' and has no transition for it");
  EXPECT_EQ(state_events(), (Events{"entered locate", "exited locate failed"}));
}

TEST_F(StateMachine, ThrowingSkillBecomesAPluginErrorNamingTheState) {
  load(R"(schema_version: 1
initial: boom
states:
  - name: boom
    skill: test_throws
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  try {
    step();
    ADD_FAILURE() << "no exception";
  } catch (const PluginError& e) {
    EXPECT_STREQ(e.what(), "state 'boom' (skill 'test_throws'): tick exploded on purpose");
  }
  EXPECT_EQ(test::trace(),
            (Events{"activate boom", "entered boom", "deactivate boom", "exited boom failed"}));
  EXPECT_EQ(behavior().outcome(), "fault");
}

TEST_F(StateMachine, SkillThrowingInActivateIsAFaultAndKeepsNoConnection) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_throws
    params: { in: activate }
)");
  try {
    step();
    ADD_FAILURE() << "no exception";
  } catch (const PluginError& e) {
    EXPECT_STREQ(e.what(),
                 "state 'a' (skill 'test_throws'): activate failed: activate exploded on purpose");
  }
  pipeline_->events().mark_seen(Detection{});
  EXPECT_EQ(test::listener_calls, 0);
  EXPECT_EQ(state_events(), Events{});  // never entered
  EXPECT_EQ(behavior().outcome(), "fault");
  EXPECT_EQ(step(), BehaviorStatus::failed);  // stays finished, no second attempt
}

TEST_F(StateMachine, SkillThrowingInDeactivateStillLosesItsConnections) {
  load(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: test_throws
    params: { in: deactivate }
    transitions: [{ event: mark_lost, to: b }]
  - name: b
    skill: wait
)");
  step();
  pipeline_->events().mark_seen(Detection{});
  EXPECT_EQ(test::listener_calls, 1);
  pipeline_->events().mark_lost();
  try {
    step();
    ADD_FAILURE() << "no exception";
  } catch (const PluginError& e) {
    EXPECT_STREQ(e.what(),
                 "state 'a' (skill 'test_throws'): deactivate failed: deactivate "
                 "exploded on purpose");
  }
  pipeline_->events().mark_seen(Detection{});
  EXPECT_EQ(test::listener_calls, 1);
  EXPECT_EQ(behavior().outcome(), "fault");
}

TEST_F(StateMachine, DeactivatingInsideANestedMachineLeavesInnerThenOuter) {
  write("inner.yaml", R"(schema_version: 1
initial: x
states:
  - name: x
    skill: test_outcome
    params: { after_ticks: 0 }
)");
  load(R"(schema_version: 1
initial: inner
states:
  - name: inner
    skill: state_machine
    params: { definition: inner.yaml }
)");
  step();
  step();
  pipeline_->deactivate();
  EXPECT_EQ(state_events(), (Events{"entered inner", "entered inner/x", "exited inner/x running",
                                    "exited inner running"}));
  // Activated again, both machines start over.
  test::trace().clear();
  pipeline_->activate();
  step();
  EXPECT_EQ(state_events(), (Events{"entered inner", "entered inner/x"}));
}

TEST_F(StateMachine, WaitSucceedsAfterItsDuration) {
  load(R"(schema_version: 1
initial: first
states:
  - name: first
    skill: wait
    params: { duration_s: 0.25 }
    transitions: [{ on: succeeded, to: second }]
  - name: second
    skill: wait
    params: { duration_s: 0.25 }
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  // first: entered at t = 0, 0.3 >= 0.25 at tick 3; second: entered at t = 0.3, done at
  // t = 0.6 (tick 6).
  std::vector<std::uint64_t> exits;
  boost::signals2::scoped_connection c = pipeline_->events().state_exited.connect(
      [&](const std::string&, BehaviorStatus) { exits.push_back(tick_ - 1); });
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(exits, (std::vector<std::uint64_t>{3, 6}));
  EXPECT_EQ(behavior().reason(), "waited 0.25 s");
}

// The real scheduler: the test backend shows the mark on ticks [4, 12); the detector sees it
// there, mark_seen fires on tick 4 and mark_lost after two frames without it (tick 13).
TEST_F(StateMachine, SchedulerMarkEventsDriveTransitions) {
  write("main.yaml", R"(schema_version: 1
initial: search
states:
  - name: search
    skill: test_outcome
    params: { after_ticks: 0 }
    transitions: [{ event: mark_seen, to: track }]
  - name: track
    skill: test_outcome
    params: { after_ticks: 0 }
    transitions: [{ event: mark_lost, finish: lost }]
)");
  const std::string config = R"(schema_version: 1
backend: { plugin: test_backend, params: { mark_from_tick: 4, mark_until_tick: 12 } }
scheduler: { period_ms: 32, mark_lost_after_frames: 2 }
pipeline:
  detection: { plugin: test_red }
behavior: { plugin: state_machine, params: { definition: main.yaml } }
)";
  SimClock clock;
  auto pipeline = load_pipeline_text(config, config_label(), clock);
  std::vector<std::string> lines;
  Scheduler scheduler(*pipeline, clock);
  boost::signals2::scoped_connection a =
      pipeline->events().state_entered.connect([&](const std::string& s) {
        lines.push_back(fmt::format("{} entered {}", scheduler.ticks(), s));
      });
  boost::signals2::scoped_connection b =
      pipeline->events().state_exited.connect([&](const std::string& s, BehaviorStatus) {
        lines.push_back(fmt::format("{} exited {}", scheduler.ticks(), s));
      });
  EXPECT_EQ(scheduler.run_for(100), BehaviorStatus::failed);
  EXPECT_EQ(scheduler.ticks(), 14u);
  EXPECT_EQ(lines,
            (Events{"0 entered search", "4 exited search", "4 entered track", "13 exited track"}));
  EXPECT_EQ(pipeline->behavior()->outcome(), "lost");
}

TEST_F(StateMachine, SchedulerReportsAThrowingSkillAsAFault) {
  write("main.yaml", R"(schema_version: 1
initial: prepare
states:
  - name: prepare
    skill: wait
    params: { duration_s: 0.05 }
    transitions: [{ on: succeeded, to: boom }]
  - name: boom
    skill: test_throws
)");
  const std::string config = R"(schema_version: 1
backend: { plugin: test_backend }
behavior: { plugin: state_machine, params: { definition: main.yaml } }
)";
  SimClock clock;
  auto pipeline = load_pipeline_text(config, config_label(), clock);
  std::vector<std::string> faults;
  boost::signals2::scoped_connection c = pipeline->events().plugin_fault.connect(
      [&](const Fault& f) { faults.push_back(f.stage + " " + f.instance + ": " + f.what); });
  Scheduler scheduler(*pipeline, clock);
  EXPECT_EQ(scheduler.run_for(100), BehaviorStatus::failed);
  EXPECT_EQ(faults,
            (Events{"behavior behavior: state 'boom' (skill 'test_throws'): tick exploded on "
                    "purpose"}));
}

// --- load-time checks (more, with exact messages, in tests/config_errors/) ---------------------

class StateMachineChecks : public StateMachine {
 protected:
  // The diagnostics of a config running `definition`, with the folder cut to "DIR".
  std::vector<std::string> check(const std::string& definition) {
    write("main.yaml", definition);
    const Diagnostics d = check_config_text(config_text("main.yaml"), config_label());
    std::vector<std::string> out;
    for (const auto& item : d.items()) {
      std::string line = item.to_string();
      for (std::size_t at; (at = line.find(dir_.string())) != std::string::npos;) {
        line.replace(at, dir_.string().size(), "DIR");
      }
      out.push_back(line);
    }
    return out;
  }
};

TEST_F(StateMachineChecks, UnreachableStateIsAWarningAtCheckAndAtLoad) {
  const std::string definition = R"(schema_version: 1
initial: a
states:
  - name: a
    skill: wait
    transitions: [{ on: succeeded, finish: succeeded }]
  - name: orphan
    skill: wait
    transitions: [{ on: succeeded, to: a }]
)";
  const std::string expected =
      "DIR/main.yaml:7:11: warning: states[1].name: state 'orphan' is unreachable from the "
      "initial state 'a'";
  EXPECT_EQ(check(definition), (Events{expected}));

  load(definition);  // loads: a warning is no error
  ASSERT_EQ(pipeline_->warnings().size(), 1u);
  EXPECT_EQ(pipeline_->warnings()[0].message,
            "state 'orphan' is unreachable from the initial state 'a'");

  // pawprint check prints it and still exits 0.
  const std::string config = write("config.yaml", config_text("main.yaml"));
  const test::ToolRun run = test::run_tool("check " + config, test::Stderr::merge);
  const std::string& output = run.out;
  EXPECT_EQ(run.code, 0) << output;
  EXPECT_NE(output.find((dir_ / "main.yaml").string() +
                        ":7:11: warning: states[1].name: state 'orphan' is unreachable"),
            std::string::npos)
      << output;
}

TEST_F(StateMachineChecks, TransitionShapesAndEventNames) {
  EXPECT_EQ(
      check(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: wait
    transitions:
      - { to: a }
      - { on: succeeded, event: mark_seen, to: a }
      - { on: succeeded }
      - { on: succeeded, to: a, finish: done }
      - { event: mark_gone, to: a }
      - { on: timeout, to: a }
      - { on: Not-A-Word, to: a }
      - { on: failed, finish: "Bad Word" }
      - { on: failed, goto: a }
)"),
      (Events{"DIR/main.yaml:7:9: error: states[0].transitions[0]: a transition needs `on:` "
              "(succeeded, failed, timeout or an outcome word) or `event:` (mark_seen, "
              "mark_lost)",
              "DIR/main.yaml:8:9: error: states[0].transitions[1]: a transition has either "
              "`on:` or `event:`, not both",
              "DIR/main.yaml:9:9: error: states[0].transitions[2]: a transition needs `to:` (a "
              "state) or `finish:` (the outcome word the behaviour ends with)",
              "DIR/main.yaml:10:9: error: states[0].transitions[3]: a transition has either "
              "`to:` or `finish:`, not both",
              "DIR/main.yaml:11:18: error: states[0].transitions[4].event: unknown event "
              "'mark_gone' (did you mean 'mark_lost'?); known: mark_seen, mark_lost",
              "DIR/main.yaml:12:15: error: states[0].transitions[5].on: `on: timeout` never "
              "fires: state 'a' has no timeout_s",
              "DIR/main.yaml:13:15: error: states[0].transitions[6].on: 'Not-A-Word' is not an "
              "outcome word: expected succeeded, failed, timeout or a snake_case outcome word "
              "of skill 'wait'",
              "DIR/main.yaml:14:31: error: states[0].transitions[7].finish: 'Bad Word' is not "
              "an outcome word: expected snake_case, e.g. succeeded, not_found",
              "DIR/main.yaml:15:23: error: states[0].transitions[8].goto: unknown key (did you "
              "mean 'to'?); known: on, event, to, finish",
              "DIR/main.yaml:15:9: error: states[0].transitions[8]: a transition needs `to:` (a "
              "state) or `finish:` (the outcome word the behaviour ends with)"}));
}

TEST_F(StateMachineChecks, MaxVisitsAndAfterMaxVisits) {
  EXPECT_EQ(
      check(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: wait
    max_visits: 0
    after_max_visits: { finish: gave_up }
    transitions: [{ on: succeeded, to: b }]
  - name: b
    skill: wait
    max_visits: two
    after_max_visits: { to: serach }
  - name: search
    skill: wait
    max_visits: 2
  - name: d
    skill: wait
    after_max_visits: { finish: done }
  - name: e
    skill: wait
    max_visits: 1
    after_max_visits: { to: e }
  - name: f
    skill: wait
    max_visits: 1
    after_max_visits: { to: a, finish: "Bad Word", goto: a }
  - name: g
    skill: wait
    max_visits: 1
    after_max_visits: finish
  - name: h
    skill: wait
    max_visits: 1
    after_max_visits: { finish: "Bad Word" }
)"),
      (Events{"DIR/main.yaml:6:17: error: states[0].max_visits: expected an integer >= 1 (how "
              "often the state may be entered), got 0",
              "DIR/main.yaml:11:17: error: states[1].max_visits: expected an integer, got 'two'",
              "DIR/main.yaml:15:17: error: states[2].max_visits: max_visits needs "
              "`after_max_visits: { to: STATE }` or `{ finish: WORD }` in the same state (where "
              "the machine goes instead of entering it once more)",
              "DIR/main.yaml:18:23: error: states[3].after_max_visits: after_max_visits needs "
              "`max_visits: N` in the same state (how often the state may be entered before "
              "after_max_visits applies)",
              "DIR/main.yaml:22:29: error: states[4].after_max_visits.to: after_max_visits of "
              "state 'e' leads to the state itself, whose visits are used up; name another "
              "state or use `finish:`",
              "DIR/main.yaml:26:52: error: states[5].after_max_visits.goto: unknown key (did you "
              "mean 'to'?); known: to, finish",
              "DIR/main.yaml:26:23: error: states[5].after_max_visits: after_max_visits has "
              "either `to:` or `finish:`, not both",
              "DIR/main.yaml:30:23: error: states[6].after_max_visits: expected a map (key: "
              "value entries), got 'finish'",
              "DIR/main.yaml:34:33: error: states[7].after_max_visits.finish: 'Bad Word' is not "
              "an outcome word: expected snake_case, e.g. succeeded, not_found",
              // Targets are checked once every state is read.
              "DIR/main.yaml:12:29: error: states[1].after_max_visits.to: no state named "
              "'serach' (did you mean 'search'?); states: a, b, search, d, e, f, g, h"}));
}

TEST_F(StateMachineChecks, NestedOutcomeWordsAreChecked) {
  write("inner.yaml", R"(schema_version: 1
initial: x
states:
  - name: x
    skill: wait
    transitions: [{ on: succeeded, finish: found_it }, { on: failed, finish: gave_up }]
)");
  EXPECT_EQ(check(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: state_machine
    params: { definition: inner.yaml }
    transitions: [{ on: found_ti, finish: succeeded }, { on: gave_up, finish: failed }]
)"),
            (Events{"DIR/main.yaml:7:25: error: states[0].transitions[0].on: the nested state "
                    "machine of state 'a' never finishes with 'found_ti'; it finishes with "
                    "found_it, gave_up"}));
}

TEST_F(StateMachineChecks, NestedDefinitionErrorsNameTheirOwnFile) {
  write("inner.yaml", R"(schema_version: 1
initial: x
states:
  - name: x
    skill: wait
    params: { duration_s: -1 }
)");
  EXPECT_EQ(check(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: state_machine
    params: { definition: inner.yaml }
    transitions: [{ on: succeeded, finish: succeeded }]
)"),
            (Events{"DIR/inner.yaml:6:27: error: states[0].params.duration_s: expected a number "
                    "in [0, 1000000], got -1"}));
}

TEST_F(StateMachineChecks, ADefinitionThatContainsItselfIsAnError) {
  std::string main = (fs::weakly_canonical(dir_) / "main.yaml").string();
  if (main.rfind(dir_.string(), 0) == 0) main = "DIR" + main.substr(dir_.string().size());
  const auto got = check(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: state_machine
    params: { definition: main.yaml }
    transitions: [{ on: succeeded, finish: succeeded }]
)");
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0],
            "DIR/main.yaml:6:27: error: states[0].params.definition: the definition "
            "contains itself: " +
                main + " -> " + main);
}

TEST_F(StateMachineChecks, StateShapes) {
  EXPECT_EQ(check(R"(schema_version: 2
initial: a
colour: red
states:
  - name: a
    skill: wait
    timeout_s: 0
    transitions: [{ on: succeeded, finish: succeeded }]
  - name: Bad-Name
    skill: wait
  - skill: wait
  - name: c
    transitions: { on: succeeded }
)"),
            (Events{"DIR/main.yaml:3:1: error: colour: unknown key; known: schema_version, "
                    "description, initial, states",
                    "DIR/main.yaml:1:17: error: schema_version: unsupported schema_version 2; "
                    "this pawprint reads 1",
                    "DIR/main.yaml:7:16: error: states[0].timeout_s: expected a number > 0 "
                    "(seconds), got 0",
                    "DIR/main.yaml:9:11: error: states[1].name: state names must be snake_case "
                    "([a-z][a-z0-9_]*), e.g. search",
                    "DIR/main.yaml:11:5: error: states[2]: missing required key 'name'",
                    "DIR/main.yaml:12:5: error: states[3]: missing required key 'skill'",
                    "DIR/main.yaml:13:18: error: states[3].transitions: expected a list of "
                    "transitions, e.g. [{ on: succeeded, to: next }]"}));
}

// --- blackboard ports ---------------------------------------------------------------------------

TEST_F(StateMachineChecks, AKeyNoStateWritesIsAnErrorAtTheReadingState) {
  EXPECT_EQ(check(R"(schema_version: 1
initial: a
states:
  - name: a
    skill: wait
    transitions: [{ on: succeeded, to: b }]
  - name: b
    skill: test_reader
    transitions: [{ on: succeeded, finish: succeeded }]
)"),
            (Events{"DIR/main.yaml:7:5: error: states[1]: state 'b' (skill 'test_reader') reads "
                    "blackboard key 'test.value' (int) but no state that can run before it "
                    "writes it; no state of this machine writes it"}));
}

TEST_F(StateMachineChecks, AWriterThatOnlyRunsAfterTheReaderDoesNotCount) {
  EXPECT_EQ(check(R"(schema_version: 1
initial: read
states:
  - name: read
    skill: test_reader
    transitions: [{ on: succeeded, to: write }]
  - name: write
    skill: test_writer
    transitions: [{ on: succeeded, finish: succeeded }]
)"),
            (Events{"DIR/main.yaml:4:5: error: states[0]: state 'read' (skill 'test_reader') "
                    "reads blackboard key 'test.value' (int) but no state that can run before it "
                    "writes it; written only by 'write', which cannot run before it"}));
}

TEST_F(StateMachineChecks, AWriterOnSomePathBeforeTheReaderIsEnough) {
  // A writer earlier on the way to the reader; then (second definition) a writer that can run
  // before a later visit of the reader, through a loop: the rule is "some state that can run
  // before it", not "every path to it".
  const std::string definition = R"(schema_version: 1
initial: start
states:
  - name: start
    skill: wait
    params: { duration_s: 0 }
    transitions: [{ on: succeeded, to: write }]
  - name: write
    skill: test_writer
    params: { value: 42 }
    transitions: [{ on: succeeded, to: read }]
  - name: read
    skill: test_reader
    transitions: [{ on: succeeded, finish: succeeded }]
)";
  EXPECT_EQ(check(definition), Events{});
  load(definition);
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  EXPECT_EQ(behavior().reason(), "read 42");
  EXPECT_EQ(check(R"(schema_version: 1
initial: read
states:
  - name: read
    skill: test_reader
    transitions: [{ on: succeeded, finish: succeeded }, { on: failed, to: write }]
  - name: write
    skill: test_writer
    transitions: [{ on: succeeded, to: read }]
)"),
            Events{});
}

TEST_F(StateMachineChecks, OneKeyWithTwoTypesIsAnError) {
  EXPECT_EQ(check(R"(schema_version: 1
initial: write
states:
  - name: write
    skill: test_writer
    transitions: [{ on: succeeded, to: read }]
  - name: read
    skill: test_reader_double
    transitions: [{ on: succeeded, finish: succeeded }]
)"),
            (Events{"DIR/main.yaml:7:5: error: states[1]: state 'read' (skill "
                    "'test_reader_double') reads blackboard key 'test.value' as a double, but "
                    "state 'write' (skill 'test_writer') writes it as a int"}));
}

TEST_F(StateMachineChecks, ANestedMachineReadsWhatItsParentWroteBeforeIt) {
  write("inner.yaml", R"(schema_version: 1
initial: x
states:
  - name: x
    skill: test_reader
    transitions: [{ on: succeeded, finish: done }]
)");
  // Loaded on its own as a nested machine it is not checked (its parent may write the key).
  const std::string good = R"(schema_version: 1
initial: write
states:
  - name: write
    skill: test_writer
    params: { value: 5 }
    transitions: [{ on: succeeded, to: inner }]
  - name: inner
    skill: state_machine
    params: { definition: inner.yaml }
    transitions: [{ on: done, finish: succeeded }]
)";
  EXPECT_EQ(check(good), Events{});
  load(good);
  EXPECT_EQ(run(), BehaviorStatus::succeeded);
  // Without the writer, the parent's state that runs the nested machine is the error, naming
  // the nested state that reads the key.
  const auto bad = check(R"(schema_version: 1
initial: inner
states:
  - name: inner
    skill: state_machine
    params: { definition: inner.yaml }
    transitions: [{ on: done, finish: succeeded }]
)");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_TRUE(bad[0].rfind("DIR/main.yaml:4:5: error: states[0]: state 'inner' (skill "
                           "'state_machine') reads blackboard key 'test.value' (int), read by "
                           "its state 'x' (skill 'test_reader') of ",
                           0) == 0)
      << bad[0];
  EXPECT_NE(bad[0].find("inner.yaml, but no state that can run before it writes it; no state "
                        "of this machine writes it"),
            std::string::npos)
      << bad[0];
}

TEST_F(StateMachineChecks, TheNestedMachineSkillForwardsItsStatesPorts) {
  write("inner.yaml", R"(schema_version: 1
initial: x
states:
  - name: x
    skill: test_reader
    transitions: [{ on: succeeded, to: y }]
  - name: y
    skill: test_writer
    transitions: [{ on: succeeded, finish: done }]
)");
  Diagnostics d;
  const auto inner = state_machine::load_definition(dir_ / "inner.yaml", d, false);
  ASSERT_TRUE(inner) << d.to_string();
  const SkillPorts ports = inner->ports();
  ASSERT_EQ(ports.list().size(), 2u);
  EXPECT_EQ(ports.list()[0].key, "test.value");
  EXPECT_EQ(ports.list()[0].access, PortAccess::read);
  EXPECT_TRUE(ports.list()[0].required);
  EXPECT_EQ(ports.list()[1].key, "test.value");
  EXPECT_EQ(ports.list()[1].access, PortAccess::write);
  EXPECT_FALSE(ports.list()[1].required);
  // As a top-level machine the same file is an error (x reads before y writes).
  Diagnostics top;
  EXPECT_FALSE(state_machine::load_definition(dir_ / "inner.yaml", top, true));
  EXPECT_EQ(top.error_count(), 1u) << top.to_string();
}

TEST_F(StateMachineChecks, TheShippedReachMarkDefinitionPassesThePortsCheck) {
  Diagnostics d;
  const auto def = state_machine::load_definition(
      fs::path(PAWPRINT_SOURCE_DIR) / "behaviors/reach_mark.yaml", d, true);
  ASSERT_TRUE(def) << d.to_string();
  EXPECT_EQ(d.error_count(), 0u) << d.to_string();
  // reach needs what locate writes: dropping locate and relocate breaks it.
  const auto& reach = def->states[static_cast<std::size_t>(def->index_of("reach"))];
  ASSERT_NE(reach.ports.find("reach.path", PortAccess::read), nullptr);
  EXPECT_TRUE(reach.ports.find("reach.path", PortAccess::read)->required);
}

TEST_F(StateMachineChecks, ConfiguringDirectlyThrowsTheDiagnostics) {
  const std::string file = write("main.yaml", R"(schema_version: 1
initial: nowhere
states:
  - name: a
    skill: wait
)");
  auto behavior = Registry::instance().create<Behavior>("state_machine");
  ASSERT_NE(behavior, nullptr);
  ParamSet params;
  params.set("definition", file, true);
  try {
    behavior->configure(params, PluginContext{});
    ADD_FAILURE() << "configure accepted a bad definition";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().items().size(), 1u);
    EXPECT_EQ(e.diagnostics().items()[0].to_string(),
              file + ":2:10: error: initial: no state named 'nowhere'; states: a");
  }
}

}  // namespace
}  // namespace pawprint
