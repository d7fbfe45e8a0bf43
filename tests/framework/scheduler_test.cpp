// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/runtime/scheduler.hpp"

namespace pawprint {
namespace {

// Records every event as a line of text (wall-clock durations left out: they are not
// deterministic by nature).
struct Trace {
  std::vector<std::string> lines;
  std::vector<boost::signals2::scoped_connection> connections;

  explicit Trace(EventBus& e) {
    connections.emplace_back(e.frame_captured.connect([this](const CameraFrame& f) {
      lines.push_back(fmt::format("frame {} t={:.6f}", f.sequence, f.timestamp_s));
    }));
    connections.emplace_back(
        e.marks_detected.connect([this](const std::vector<Detection>& d, const CameraFrame&) {
          std::string s = fmt::format("detected {}", d.size());
          for (const auto& x : d)
            s += fmt::format(" ({:.4f},{:.4f})", x.centre_px.x(), x.centre_px.y());
          lines.push_back(s);
        }));
    connections.emplace_back(
        e.mark_seen.connect([this](const Detection&) { lines.push_back("mark_seen"); }));
    connections.emplace_back(e.mark_lost.connect([this] { lines.push_back("mark_lost"); }));
    connections.emplace_back(e.joint_command_sent.connect([this](const JointCommand& c) {
      lines.push_back(fmt::format("command pan={:.6f} n={}",
                                  c.target_rad[index_of(JointId::head_pan)].value_or(-9),
                                  c.count()));
    }));
    connections.emplace_back(e.plugin_fault.connect([this](const Fault& f) {
      lines.push_back("fault " + f.stage + " " + f.instance + " " + f.plugin + ": " + f.what);
    }));
    connections.emplace_back(e.behavior_finished.connect([this](BehaviorStatus s) {
      lines.push_back("finished " + std::string(behavior_status_name(s)));
    }));
    connections.emplace_back(e.tick_completed.connect([this](const TickStats& s) {
      lines.push_back(fmt::format("tick {} t={:.6f}", s.tick, s.time_s));
    }));
  }
};

const char* kConfig = R"(
backend: { plugin: test_backend, params: { frame_every_ticks: 2, mark_from_tick: 4, mark_until_tick: 12 } }
scheduler: { period_ms: 32, mark_lost_after_frames: 2 }
pipeline:
  detection: { plugin: test_red }
behavior: { plugin: test_script, params: { succeed_after_ticks: 30 } }
)";

std::vector<std::string> run_once() {
  SimClock clock;
  auto p = load_pipeline_text(kConfig, "determinism.yaml", clock);
  Trace trace(p->events());
  Scheduler s(*p, clock);
  EXPECT_EQ(s.run_for(100), BehaviorStatus::succeeded);
  EXPECT_EQ(s.ticks(), 30u);
  EXPECT_NEAR(clock.now_s(), 30 * 0.032, 1e-12);
  return trace.lines;
}

TEST(Scheduler, TwoRunsGiveIdenticalEventTraces) {
  const auto a = run_once();
  const auto b = run_once();
  ASSERT_GT(a.size(), 60u);
  EXPECT_EQ(a, b);
  // The trace has the shape the tick order promises: frames every 2nd tick, the mark seen once
  // when it appears at tick 4 and lost after 2 markless frames once it is gone at tick 12.
  EXPECT_EQ(std::count(a.begin(), a.end(), "mark_seen"), 1);
  EXPECT_EQ(std::count(a.begin(), a.end(), "mark_lost"), 1);
  EXPECT_EQ(a.front(), "frame 0 t=0.000000");
  EXPECT_EQ(a.back(), "finished succeeded");
}

TEST(Scheduler, DetectionsArriveAtTheMarkCentre) {
  SimClock clock;
  auto p = load_pipeline_text(kConfig, "d.yaml", clock);
  Scheduler s(*p, clock);
  s.run_for(5);  // tick 4 has a frame with the mark
  const Perception& seen = s.last_perception();
  ASSERT_NE(seen.frame, nullptr);
  ASSERT_EQ(seen.detections.size(), 1u);
  // test_backend draws a 12x12 square with its top-left at (20 + 7t mod 160, 30 + 3t mod 110).
  EXPECT_DOUBLE_EQ(seen.detections[0].centre_px.x(), 20 + 28 + 5.5);
  EXPECT_DOUBLE_EQ(seen.detections[0].centre_px.y(), 30 + 12 + 5.5);
}

TEST(Scheduler, RunUntilStopsWhenThePredicateHolds) {
  SimClock clock;
  auto p = load_pipeline_text(kConfig, "u.yaml", clock);
  Scheduler s(*p, clock);
  bool seen = false;
  boost::signals2::scoped_connection c =
      p->events().mark_seen.connect([&](const Detection&) { seen = true; });
  EXPECT_EQ(s.run_until([&] { return seen; }, 1000), BehaviorStatus::running);
  EXPECT_EQ(s.ticks(), 5u);
}

TEST(Scheduler, ThrowingBehaviourBecomesAFaultAndAFailure) {
  SimClock clock;
  auto p = load_pipeline_text(
      "backend: { plugin: test_backend }\nbehavior: { plugin: throws_in_tick, params: { "
      "throw_at_tick: 3 } }\n",
      "f.yaml", clock);
  Trace trace(p->events());
  Scheduler s(*p, clock);
  EXPECT_EQ(s.run_for(50), BehaviorStatus::failed);
  EXPECT_EQ(s.ticks(), 3u);  // ticks 0..2 completed; tick 3 failed
  ASSERT_GE(trace.lines.size(), 2u);
  EXPECT_EQ(trace.lines[trace.lines.size() - 2],
            "fault behavior behavior throws_in_tick: tick exploded on purpose");
  EXPECT_EQ(trace.lines.back(), "finished failed");
  EXPECT_EQ(s.tick(), BehaviorStatus::failed);  // stays failed, no crash
}

TEST(Scheduler, ThrowingDetectorBecomesAFault) {
  SimClock clock;
  auto p = load_pipeline_text(
      "backend: { plugin: test_backend }\npipeline: { detection: { plugin: throws_in_detect } }\n"
      "behavior: { plugin: test_script }\n",
      "f.yaml", clock);
  std::vector<Fault> faults;
  boost::signals2::scoped_connection c =
      p->events().plugin_fault.connect([&](const Fault& f) { faults.push_back(f); });
  Scheduler s(*p, clock);
  EXPECT_EQ(s.run_for(5), BehaviorStatus::failed);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].instance, "pipeline.detection");
  EXPECT_EQ(faults[0].what, "detector exploded on purpose");
}

TEST(Scheduler, TwoProducersForOneJointAreRejected) {
  SimClock clock;
  auto p = load_pipeline_text(
      "backend: { plugin: test_backend }\nbehavior: { plugin: claims_same_joint }\n", "c.yaml",
      clock);
  std::vector<Fault> faults;
  int commands = 0;
  boost::signals2::scoped_connection c1 =
      p->events().plugin_fault.connect([&](const Fault& f) { faults.push_back(f); });
  boost::signals2::scoped_connection c2 =
      p->events().joint_command_sent.connect([&](const JointCommand&) { ++commands; });
  Scheduler s(*p, clock);
  EXPECT_EQ(s.tick(), BehaviorStatus::failed);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].what, "joint lf_j1 was commanded by both 'gait' and 'reach' in one tick");
  EXPECT_EQ(commands, 0);  // nothing conflicting reached the backend
}

TEST(Scheduler, NeedsABackendAndABehaviour) {
  SimClock clock;
  auto p = load_pipeline_text("behavior: { plugin: test_script }\n", "n.yaml", clock);
  EXPECT_THROW({ Scheduler s(*p, clock); }, PluginError);
}

// hold_posture (a built-in behaviour) reaches its posture without any joint moving faster than
// its speed limit, then holds it and succeeds after hold_s.
TEST(HoldPosture, MovesWithinTheSpeedLimitAndHolds) {
  SimClock clock;
  auto p = load_pipeline_text(R"(
backend: { plugin: test_backend, params: { frame_every_ticks: 1000 } }
behavior:
  plugin: hold_posture
  params: { head_rad: [-0.5, 0.3, 0.2], front_leg_rad: [0.1, 0.2, 1.0], max_speed_rad_s: 0.5, hold_s: 0.5 }
)",
                              "h.yaml", clock);
  Scheduler s(*p, clock);
  JointVector previous{};
  double worst_speed = 0.0;
  std::optional<JointCommand> last;
  boost::signals2::scoped_connection c =
      p->events().joint_command_sent.connect([&](const JointCommand& cmd) {
        for (std::size_t i = 0; i < kJointCount; ++i) {
          if (!cmd.target_rad[i]) continue;
          worst_speed = std::max(worst_speed, std::fabs(*cmd.target_rad[i] - previous[i]) / 0.032);
          previous[i] = *cmd.target_rad[i];
        }
        last = cmd;
      });
  EXPECT_EQ(s.run_for(1000), BehaviorStatus::succeeded);
  EXPECT_LE(worst_speed, 0.5 + 1e-9);
  ASSERT_TRUE(last.has_value());
  EXPECT_DOUBLE_EQ(*last->target_rad[index_of(JointId::head_tilt)], -0.5);
  EXPECT_DOUBLE_EQ(*last->target_rad[index_of(JointId::rf_j3)], 1.0);
  EXPECT_DOUBLE_EQ(*last->target_rad[index_of(JointId::lh_j3)], 0.5236);
  // The slowest joint (knee, 1.0 rad at 0.5 rad/s) needs 2 s; then 0.5 s of holding.
  EXPECT_NEAR(clock.now_s(), 2.5, 0.07);
}

TEST(Clock, RealTimeClockSleepsToTheDeadline) {
  RealTimeClock clock;
  const double deadline = clock.now_s() + 0.01;
  clock.sleep_until(deadline);
  EXPECT_GE(clock.now_s(), deadline);
}

}  // namespace
}  // namespace pawprint
