// SPDX-License-Identifier: Apache-2.0
// configs/robots/*.yaml validation: the shipped file is clean; broken copies report every
// problem at once as FILE:LINE:COL: error: key.path: message.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "kin_test_support.hpp"

namespace pawprint {
namespace {

std::string shipped_text() {
  std::ifstream in(test::ers7_path());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces the first occurrence of `from` (which must exist) after `anchor`.
std::string edit(std::string text, const std::string& anchor, const std::string& from,
                 const std::string& to) {
  const std::size_t a = text.find(anchor);
  EXPECT_NE(a, std::string::npos) << anchor;
  const std::size_t p = text.find(from, a);
  EXPECT_NE(p, std::string::npos) << from;
  if (a == std::string::npos || p == std::string::npos) return text;
  return text.replace(p, from.size(), to);
}

int line_of(const std::string& text, const std::string& anchor, const std::string& needle) {
  const std::size_t p = text.find(needle, text.find(anchor));
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n'));
}

const Diagnostic* find(const Diagnostics& d, const std::string& key) {
  for (const auto& item : d.items()) {
    if (item.key_path == key) return &item;
  }
  return nullptr;
}

TEST(RobotLoader, ShippedDescriptionIsClean) {
  Diagnostics d;
  auto m = load_robot_model(test::ers7_path(), d);
  ASSERT_NE(m, nullptr) << d.to_string();
  EXPECT_TRUE(d.items().empty()) << d.to_string();
  EXPECT_EQ(m->description().name, "ERS-7");
  EXPECT_EQ(m->description().source, test::ers7_path());
}

TEST(RobotLoader, ReportsEveryErrorWithPositionAndKeyPath) {
  std::string text = shipped_text();
  text = edit(text, "  LF:", "axis: [0, -1, 0]", "axis: [0, -2, 0]");
  text = edit(text, "  RH:", "limits_deg: [-10, 88]", "limits_deg: [88, -10]");
  text = edit(text, "  LH:", "length_mm: 67.647", "lenght_mm: 67.647");
  text = edit(text, "head:", "max_speed_rad_s: 10.0574598", "max_speed_rad_s: fast");
  text = edit(text, "camera:\n  width_px", "intrinsics: fov", "intrinsics: guess");
  text = edit(text, "postures:", "lf_j3: 30", "lf_j3: 300");
  text = edit(text, "other_joints:", "mouth:", "jaw:");
  Diagnostics d;
  auto m = load_robot_model_text(text, "broken.yaml", d);
  EXPECT_EQ(m, nullptr);

  const Diagnostic* axis = find(d, "legs.LF.j1.axis");
  ASSERT_NE(axis, nullptr) << d.to_string();
  EXPECT_EQ(axis->line, line_of(text, "  LF:", "axis: [0, -2, 0]"));
  EXPECT_NE(axis->message.find("unit vector"), std::string::npos);
  EXPECT_EQ(axis->to_string().rfind("broken.yaml:" + std::to_string(axis->line) + ":", 0), 0u)
      << axis->to_string();
  EXPECT_NE(axis->to_string().find(": error: legs.LF.j1.axis: "), std::string::npos);

  EXPECT_NE(find(d, "legs.RH.j2.limits_deg"), nullptr) << d.to_string();
  const Diagnostic* typo = find(d, "legs.LH.ball.lenght_mm");
  ASSERT_NE(typo, nullptr) << d.to_string();
  EXPECT_NE(typo->message.find("did you mean 'length_mm'"), std::string::npos) << typo->message;
  EXPECT_NE(find(d, "legs.LH.ball"), nullptr) << "missing length_mm\n" << d.to_string();
  EXPECT_NE(find(d, "head.pan.max_speed_rad_s"), nullptr) << d.to_string();
  EXPECT_NE(find(d, "camera.intrinsics"), nullptr) << d.to_string();
  EXPECT_NE(find(d, "postures.webots_default.joints_deg.lf_j3"), nullptr) << d.to_string();
  EXPECT_NE(find(d, "other_joints.jaw"), nullptr) << d.to_string();
  EXPECT_NE(find(d, "other_joints"), nullptr) << "missing mouth\n" << d.to_string();
  EXPECT_GE(d.error_count(), 9u) << d.to_string();
  for (const auto& item : d.items()) {
    EXPECT_GT(item.line, 0) << item.to_string();
    EXPECT_GT(item.column, 0) << item.to_string();
  }
}

TEST(RobotLoader, RejectsLegsWhoseFirstAxesDoNotMeet) {
  // Moving the LF elevator 3 mm down puts its axis off the rotator axis: no closed form.
  const std::string text =
      edit(shipped_text(), "  LF:", "offset_mm: [0, 62.5, 0]", "offset_mm: [0, 62.5, -3]");
  Diagnostics d;
  EXPECT_EQ(load_robot_model_text(text, "skew.yaml", d), nullptr);
  const Diagnostic* e = find(d, "legs.LF.j2");
  ASSERT_NE(e, nullptr) << d.to_string();
  EXPECT_NE(e->message.find("intersect"), std::string::npos) << e->message;
}

TEST(RobotLoader, MissingFileAndBadYaml) {
  Diagnostics d;
  EXPECT_EQ(load_robot_model("/nonexistent/robot.yaml", d), nullptr);
  EXPECT_NE(d.to_string().find("no such file"), std::string::npos) << d.to_string();
  Diagnostics y;
  EXPECT_EQ(load_robot_model_text("legs: [unclosed", "bad.yaml", y), nullptr);
  EXPECT_TRUE(y.has_errors());
  Diagnostics empty;
  EXPECT_EQ(load_robot_model_text("name: x\n", "empty.yaml", empty), nullptr);
  EXPECT_NE(empty.to_string().find("missing required key 'legs'"), std::string::npos)
      << empty.to_string();
}

TEST(RobotLoader, DefaultPathFindsTheShippedFile) {
  // ctest sets PAWPRINT_SOURCE_DIR; without it the search walks up from the executable.
  EXPECT_TRUE(std::filesystem::exists(default_robot_description_path()))
      << default_robot_description_path();
}

}  // namespace
}  // namespace pawprint
