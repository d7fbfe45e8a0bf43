// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "pawprint/core/params.hpp"

namespace pawprint {
namespace {

ParamSchema example_schema() {
  ParamSchema s;
  s.integer("window_px", 9, "mask size").range(1, 63);
  s.number("min_score", 0.5, "score").range(0.0, 1.0);
  s.choice("color_space", {"rgb", "ycbcr"}, "rgb", "space");
  s.numbers("head_rad", {0, 0, 0}, "head").size(3);
  s.boolean("draw", false, "draw");
  s.path("table", "", "a table file");
  return s;
}

ParamSet validate(const std::string& yaml, Diagnostics& d) {
  auto root = load_yaml_text(yaml, "mem.yaml", d);
  EXPECT_TRUE(root.has_value());
  return validate_params((*root)["params"], example_schema(), "test plugin 'x'");
}

TEST(Params, DefaultsWhenAbsent) {
  Diagnostics d;
  ParamSet p = validate("other: 1\n", d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  EXPECT_EQ(p.get_int("window_px"), 9);
  EXPECT_DOUBLE_EQ(p.get_number("min_score"), 0.5);
  EXPECT_EQ(p.get_string("color_space"), "rgb");
  EXPECT_FALSE(p.given("window_px"));
  EXPECT_FALSE(p.has("table"));
}

TEST(Params, GivenValuesAreTypedAndPathsResolveAgainstTheFile) {
  Diagnostics d;
  auto root = load_yaml_text(
      "params: { window_px: 15, min_score: 1, color_space: ycbcr, head_rad: [0.1, -0.2, 0.3], "
      "draw: true, table: luts/a.lut }\n",
      "configs/sub/mem.yaml", d);
  ParamSet p = validate_params((*root)["params"], example_schema(), "x");
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  EXPECT_EQ(p.get_int("window_px"), 15);
  EXPECT_DOUBLE_EQ(p.get_number("min_score"), 1.0);
  EXPECT_EQ(p.get_string("color_space"), "ycbcr");
  EXPECT_EQ(p.get_numbers("head_rad"), (std::vector<double>{0.1, -0.2, 0.3}));
  EXPECT_TRUE(p.get_bool("draw"));
  EXPECT_EQ(p.get_path("table"), std::filesystem::path("configs/sub/luts/a.lut"));
  EXPECT_TRUE(p.given("window_px"));
}

TEST(Params, AllErrorsAreReportedAtOnceWithPositions) {
  Diagnostics d;
  validate("params:\n  window_px: 0\n  min_scor: 0.3\n  color_space: hsv\n  head_rad: [1, 2]\n", d);
  ASSERT_EQ(d.error_count(), 4u) << d.to_string();
  const auto& items = d.items();
  EXPECT_EQ(items[0].to_string(),
            "mem.yaml:3:3: error: params.min_scor: unknown parameter for test plugin 'x' (did you "
            "mean 'min_score'?); known: window_px, min_score, color_space, head_rad, draw, table");
  EXPECT_EQ(items[1].to_string(),
            "mem.yaml:2:14: error: params.window_px: expected an integer in [1, 63], got 0");
  EXPECT_EQ(items[2].to_string(),
            "mem.yaml:4:16: error: params.color_space: 'hsv' is not one of rgb, ycbcr");
  EXPECT_EQ(items[3].to_string(),
            "mem.yaml:5:13: error: params.head_rad: expected a list of 3 numbers, got 2");
}

TEST(Params, GettersRejectProgrammerErrors) {
  ParamSet p = default_params(example_schema());
  EXPECT_THROW(p.get_int("nope"), std::logic_error);
  EXPECT_THROW(p.get_string("window_px"), std::logic_error);
}

TEST(Params, SchemaRejectsDuplicateKeys) {
  ParamSchema s;
  s.integer("a", 1, "a");
  EXPECT_THROW(s.number("a", 1.0, "again"), std::logic_error);
}

TEST(Params, ClosestMatchSuggestsOnlyPlausibleTypos) {
  EXPECT_EQ(closest_match("lookup_tabel", {"calibration", "lookup_table"}), "lookup_table");
  EXPECT_EQ(closest_match("zzzzzz", {"calibration", "lookup_table"}), "");
}

}  // namespace
}  // namespace pawprint
