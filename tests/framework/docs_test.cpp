// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/runtime/schema_docs.hpp"

namespace pawprint {
namespace {

// docs/config_reference.md is generated from the registry; it must match what the registry says
// now. Regenerate: ./build/pawprint schema --all --markdown > docs/config_reference.md
TEST(Docs, ConfigReferenceIsUpToDate) {
  std::ifstream in(std::string(PAWPRINT_SOURCE_DIR) + "/docs/config_reference.md");
  ASSERT_TRUE(in) << "docs/config_reference.md is missing";
  std::stringstream file;
  file << in.rdbuf();
  EXPECT_EQ(file.str(), config_reference_markdown())
      << "docs/config_reference.md is stale; regenerate it with\n"
         "  ./build/pawprint schema --all --markdown > docs/config_reference.md";
}

TEST(Docs, ReferenceDocumentsEveryBuiltInPluginAndNoTestDouble) {
  const std::string md = config_reference_markdown();
  EXPECT_NE(md.find("### `hold_posture` (behavior)"), std::string::npos);
  EXPECT_NE(md.find("`max_speed_rad_s`"), std::string::npos);
  EXPECT_EQ(md.find("throws_in_configure"), std::string::npos);
}

// A skill's schema shows its blackboard ports (pawprint schema, --json, the reference).
TEST(Docs, SkillSchemasShowTheirBlackboardPorts) {
  const PluginInfo* reach = Registry::instance().find(Skill::kStage, "reach_paw");
  ASSERT_NE(reach, nullptr);
  const nlohmann::json j = schema_json(*reach);
  ASSERT_TRUE(j.contains("ports"));
  bool path = false;
  for (const auto& p : j["ports"]) {
    if (p["key"] == "reach.path") {
      path = true;
      EXPECT_EQ(p["type"], "pawprint::skills::ReachPathRequest");
      EXPECT_EQ(p["access"], "read");
      EXPECT_EQ(p["required"], true);
    }
  }
  EXPECT_TRUE(path) << j.dump(2);
  const std::string md = schema_markdown(*reach);
  EXPECT_NE(md.find("| `reach.path` | `pawprint::skills::ReachPathRequest` | reads | "),
            std::string::npos)
      << md;
  // Other stages have no ports.
  const PluginInfo* hold = Registry::instance().find("behavior", "hold_posture");
  ASSERT_NE(hold, nullptr);
  EXPECT_FALSE(schema_json(*hold).contains("ports"));
}

}  // namespace
}  // namespace pawprint

namespace pawprint {
namespace {

// Every config shipped in configs/ must validate (a user's first contact with the project).
TEST(ShippedConfigs, AllValidate) {
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::string(PAWPRINT_SOURCE_DIR) + "/configs")) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().parent_path().filename() == "robots") continue;  // robot descriptions
    if (entry.path().parent_path().filename() == "worlds") continue;  // simulator worlds
    if (entry.path().parent_path().filename() == "eval") continue;    // eval sampling regions
    const Diagnostics d = check_config(entry.path());
    EXPECT_FALSE(d.has_errors()) << d.to_string();
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

}  // namespace
}  // namespace pawprint
