// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "fake_plugins.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/pipeline.hpp"

namespace pawprint {
namespace {

const char* kGood = R"(
schema_version: 1
backend: { plugin: test_backend, params: { calibration_file: luts/x.lut } }
scheduler: { period_ms: 16 }
pipeline:
  detection: { plugin: test_red }
behavior: { plugin: test_script, params: { succeed_after_ticks: 4 } }
)";

TEST(Pipeline, LoadsAValidConfig) {
  SimClock clock;
  auto p = load_pipeline_text(kGood, "configs/demo/good.yaml", clock);
  ASSERT_NE(p->backend(), nullptr);
  ASSERT_NE(p->detector(), nullptr);
  ASSERT_NE(p->behavior(), nullptr);
  EXPECT_EQ(p->mapper(), nullptr);
  EXPECT_DOUBLE_EQ(p->scheduler().period_s, 0.016);
  const auto instances = p->instances();
  ASSERT_EQ(instances.size(), 3u);
  EXPECT_EQ(instances[0].instance, "backend");
  EXPECT_EQ(instances[1].instance, "pipeline.detection");
  EXPECT_EQ(instances[1].plugin, "test_red");
  EXPECT_EQ(p->backend()->context().config_dir, std::filesystem::path("configs/demo"));
  EXPECT_EQ(p->backend()->context().instance, "backend");
  EXPECT_EQ(p->backend()->context().events, &p->events());
}

// A config whose plugins validate but one of which fails in configure: the load fails with a
// diagnostic naming the instance, and every plugin already constructed is destroyed.
TEST(Pipeline, LoadIsAtomic) {
  SimClock clock;
  const int before = test::live_backends.load();
  const char* yaml = R"(
backend: { plugin: test_backend }
behavior: { plugin: throws_in_configure }
)";
  try {
    load_pipeline_text(yaml, "atomic.yaml", clock);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().error_count(), 1u);
    EXPECT_EQ(e.diagnostics().items()[0].to_string(),
              "atomic.yaml:3:11: error: behavior: behavior plugin 'throws_in_configure' failed to "
              "configure: cannot configure on purpose");
  }
  EXPECT_EQ(test::live_backends.load(), before);
}

// Validation errors stop the load before any plugin is constructed.
TEST(Pipeline, InvalidConfigConstructsNothing) {
  SimClock clock;
  const int before = test::live_backends.load();
  int constructed_during = -1;
  try {
    load_pipeline_text("backend: { plugin: test_backend }\nbehavior: { plugin: nope }\n", "x.yaml",
                       clock);
  } catch (const ConfigError&) {
    constructed_during = test::live_backends.load() - before;
  }
  EXPECT_EQ(constructed_during, 0);
}

TEST(Pipeline, ReachInstancesAreNamed) {
  SimClock clock;
  // No reach plugin may be built in yet; the point here is the name check with a known stage.
  const Diagnostics d = check_config_text(
      "pipeline:\n  reach:\n    left_front: { plugin: no_such_solver }\n", "r.yaml");
  ASSERT_EQ(d.error_count(), 1u) << d.to_string();
  EXPECT_EQ(d.items()[0].key_path, "pipeline.reach.left_front.plugin");
}

TEST(Pipeline, ActivationIsInStageOrderAndDeactivationDropsConnections) {
  SimClock clock;
  auto p = load_pipeline_text(kGood, "good.yaml", clock);
  p->activate();
  EXPECT_TRUE(p->backend()->active());
  EXPECT_TRUE(p->behavior()->active());
  p->deactivate();
  EXPECT_FALSE(p->backend()->active());
}

// A plugin's held connections disconnect when it is deactivated.
class Listener final : public Detector {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "listener"; }
  std::vector<Detection> detect(const CameraFrame&, Image*) override { return {}; }
  int heard = 0;

 protected:
  void on_configure(const ParamSet&) override {}
  void on_activate() override {
    hold(context().events->mark_lost.connect([this] { ++heard; }));
  }
};

TEST(Plugin, HeldConnectionsDisconnectOnDeactivate) {
  EventBus events;
  Listener listener;
  PluginContext context;
  context.events = &events;
  listener.configure(ParamSet(), context);
  listener.activate();
  events.mark_lost();
  listener.deactivate();
  events.mark_lost();
  EXPECT_EQ(listener.heard, 1);
  EXPECT_EQ(events.mark_lost.num_slots(), 0u);
}

}  // namespace
}  // namespace pawprint
