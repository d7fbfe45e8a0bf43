// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "pawprint/core/errors.hpp"
#include "pawprint/core/events.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/registry.hpp"
#include "robot_fixture.hpp"

namespace pawprint {
namespace {

bool is_test_double(const PluginInfo& info) { return info.source.rfind("tests/", 0) == 0; }

TEST(Registry, BuiltInPluginsAreRegisteredFromTheirOwnSource) {
  const PluginInfo* hold = Registry::instance().find("behavior", "hold_posture");
  ASSERT_NE(hold, nullptr);
  EXPECT_EQ(hold->source, "plugins/behavior/hold_posture/hold_posture.cpp");
  EXPECT_FALSE(hold->description.empty());
  EXPECT_TRUE(Registry::instance().problems().empty()) << join(Registry::instance().problems());
}

TEST(Registry, DuplicateNameIsRecordedWithBothSources) {
  Registry& r = Registry::instance();
  const auto before = r.problems().size();
  r.add(PluginInfo{"behavior", "hold_posture", "impostor", "somewhere/else.cpp",
                   [] { return ParamSchema(); }, [] { return std::unique_ptr<Plugin>(); }});
  ASSERT_EQ(r.problems().size(), before + 1);
  const std::string& problem = r.problems().back();
  EXPECT_NE(problem.find("plugins/behavior/hold_posture/hold_posture.cpp"), std::string::npos)
      << problem;
  EXPECT_NE(problem.find("somewhere/else.cpp"), std::string::npos) << problem;
  EXPECT_THROW(r.check(), PluginLoadError);
  // The first registration stays the one in use.
  EXPECT_EQ(r.find("behavior", "hold_posture")->source,
            "plugins/behavior/hold_posture/hold_posture.cpp");
  const_cast<std::vector<std::string>&>(r.problems()).pop_back();  // leave the registry clean
  EXPECT_NO_THROW(r.check());
}

TEST(Registry, NamesMustBeSnakeCase) {
  Registry& r = Registry::instance();
  const auto before = r.problems().size();
  r.add(PluginInfo{"detection", "ColorMask", "bad name", "x.cpp", [] { return ParamSchema(); },
                   [] { return std::unique_ptr<Plugin>(); }});
  ASSERT_EQ(r.problems().size(), before + 1);
  EXPECT_NE(r.problems().back().find("snake_case"), std::string::npos);
  EXPECT_EQ(r.find("detection", "ColorMask"), nullptr);
  const_cast<std::vector<std::string>&>(r.problems()).pop_back();
}

TEST(Registry, UnknownNameCreatesNothing) {
  EXPECT_EQ(Registry::instance().create<Detector>("no_such_detector"), nullptr);
  // Names are per stage: a behaviour name does not create a detector.
  EXPECT_EQ(Registry::instance().create<Detector>("hold_posture"), nullptr);
}

TEST(Registry, ListIsInStageOrderThenByName) {
  const auto all = Registry::instance().list();
  ASSERT_GE(all.size(), 2u);
  const auto& stages = Registry::stages();
  auto rank = [&](const std::string& s) {
    return std::find(stages.begin(), stages.end(), s) - stages.begin();
  };
  for (std::size_t i = 1; i < all.size(); ++i) {
    const bool ordered = rank(all[i - 1]->stage) < rank(all[i]->stage) ||
                         (all[i - 1]->stage == all[i]->stage && all[i - 1]->name < all[i]->name);
    EXPECT_TRUE(ordered) << all[i - 1]->name << " before " << all[i]->name;
  }
}

// Every built-in plugin must validate and configure with its defaults, given the repository's
// robot description.
TEST(Registry, EveryBuiltInPluginConfiguresWithItsDefaults) {
  const auto robot = test::ers7();
  int checked = 0;
  for (const PluginInfo* info : Registry::instance().list()) {
    if (is_test_double(*info)) continue;
    SCOPED_TRACE(info->stage + "/" + info->name);
    const ParamSchema schema = info->schema();
    bool has_required = false;
    for (const auto& spec : schema.specs()) has_required = has_required || spec.required;
    if (has_required) continue;  // covered by the plugin's own tests with real values
    std::unique_ptr<Plugin> plugin = info->create();
    ASSERT_NE(plugin, nullptr);
    EventBus events;
    PluginContext context;
    context.instance = "test";
    context.plugin = info->name;
    context.events = &events;
    context.robot = robot;
    EXPECT_NO_THROW({
      plugin->configure(default_params(schema), context);
      plugin->activate();
      plugin->deactivate();
    });
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

}  // namespace
}  // namespace pawprint
