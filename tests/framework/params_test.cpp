// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "pawprint/core/params.hpp"
#include "pawprint/core/settings_schema.hpp"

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

// --- SettingsSchema: parameters bound to the fields of a settings struct --------------------

enum class Shade : std::uint8_t { light, dark, mid };

struct Inner {
  int level = 7;
  double gain = 0.25;
};

struct Example {
  double sigma_px = 1.5;
  int window_px = 9;
  std::int64_t big = 5000000000;
  std::uint8_t small = 200;
  bool draw = true;
  std::string name = "first";
  Shade shade = Shade::dark;
  std::vector<double> head_rad{0.1, -0.2, 0.3};
  std::vector<std::string> tags{"a", "b"};
  std::filesystem::path table;
  std::optional<std::filesystem::path> world;
  Inner inner;
  float ratio = 0.5f;
};

SettingsSchema<Example> example_settings() {
  using S = Example;
  SettingsSchema<S> s;
  s.number("sigma_px", &S::sigma_px, "blur").range(0.0, 2.0);
  s.integer("window_px", &S::window_px, "window").range(1, 63);
  s.integer("big", &S::big, "a wide integer");
  s.integer("small", &S::small, "a byte; no range, so the field's type limits it");
  s.boolean("draw", &S::draw, "draw");
  s.string("name", &S::name, "a name");
  s.choice("shade", &S::shade,
           {{"light", Shade::light}, {"dark", Shade::dark}, {"mid", Shade::mid}}, "a shade");
  s.numbers("head_rad", &S::head_rad, "head").size(3).range(-1.6, 1.6);
  s.strings("tags", &S::tags, "tags");
  s.path("table", &S::table, "a table file");
  s.path("world", &S::world, "a world file");
  s.nested(&S::inner, [](SettingsSchema<Inner>& in) {
    in.integer("level", &Inner::level, "inner level").range(0, 10);
    in.number("gain", &Inner::gain, "inner gain");
  });
  s.number("ratio", &S::ratio, "a float field");
  return s;
}

Example fill_from(const std::string& yaml, Diagnostics& d, const std::string& file = "mem.yaml") {
  auto root = load_yaml_text(yaml, file, d);
  EXPECT_TRUE(root.has_value());
  const ParamSet p = validate_params((*root)["params"], example_settings().schema(), "x");
  return example_settings().fill(p);
}

TEST(SettingsSchema, GeneratedSchemaHasTheSpecsInOrderWithTheStructDefaults) {
  const ParamSchema schema = example_settings().schema();
  EXPECT_EQ(schema.keys(), (std::vector<std::string>{"sigma_px", "window_px", "big", "small",
                                                     "draw", "name", "shade", "head_rad", "tags",
                                                     "table", "world", "level", "gain", "ratio"}));
  const auto spec = [&](const char* key) { return *schema.find(key); };
  EXPECT_EQ(spec("sigma_px").type, ParamType::number);
  EXPECT_EQ(spec("sigma_px").default_text(), "1.5");
  EXPECT_EQ(spec("sigma_px").expectation(), "a number in [0, 2]");
  EXPECT_EQ(spec("window_px").type, ParamType::integer);
  EXPECT_EQ(spec("window_px").default_text(), "9");
  EXPECT_EQ(spec("window_px").expectation(), "an integer in [1, 63]");
  EXPECT_EQ(spec("big").default_text(), "5000000000");
  EXPECT_EQ(spec("small").default_text(), "200");
  EXPECT_FALSE(spec("small").min.has_value());  // the type's limits are not written into the schema
  EXPECT_EQ(spec("draw").type, ParamType::boolean);
  EXPECT_EQ(spec("draw").default_text(), "true");
  EXPECT_EQ(spec("name").type, ParamType::string);
  EXPECT_EQ(spec("name").default_text(), "first");
  EXPECT_EQ(spec("shade").type, ParamType::choice);
  EXPECT_EQ(spec("shade").choices, (std::vector<std::string>{"light", "dark", "mid"}));
  EXPECT_EQ(spec("shade").default_text(), "dark");
  EXPECT_EQ(spec("head_rad").type, ParamType::number_list);
  EXPECT_EQ(spec("head_rad").default_text(), "[0.1, -0.2, 0.3]");
  EXPECT_EQ(spec("head_rad").list_size, 3);
  EXPECT_EQ(spec("head_rad").expectation(), "a list of 3 numbers, each in [-1.6, 1.6]");
  EXPECT_EQ(spec("tags").type, ParamType::string_list);
  EXPECT_EQ(spec("tags").default_text(), "[a, b]");
  EXPECT_EQ(spec("table").type, ParamType::path);
  EXPECT_EQ(spec("table").default_text(), "(none)");
  EXPECT_EQ(spec("world").default_text(), "(none)");
  EXPECT_EQ(spec("level").default_text(), "7");
  EXPECT_EQ(spec("level").expectation(), "an integer in [0, 10]");
  EXPECT_EQ(spec("gain").default_text(), "0.25");
  EXPECT_EQ(spec("ratio").default_text(), "0.5");
  EXPECT_FALSE(spec("sigma_px").required);
}

TEST(SettingsSchema, SameSchemaAsDeclaredByHand) {
  ParamSchema hand;
  hand.number("sigma_px", 1.5, "blur").range(0.0, 2.0);
  hand.choice("shade", {"light", "dark", "mid"}, "dark", "a shade");
  hand.path("table", "", "a table file");
  hand.required("leg", ParamType::choice, "a leg").choices = {"LF", "RF"};
  struct S {
    double sigma_px = 1.5;
    Shade shade = Shade::dark;
    std::filesystem::path table;
    int leg = 0;
  };
  SettingsSchema<S> bound;
  bound.number("sigma_px", &S::sigma_px, "blur").range(0.0, 2.0);
  bound.choice("shade", &S::shade,
               {{"light", Shade::light}, {"dark", Shade::dark}, {"mid", Shade::mid}}, "a shade");
  bound.path("table", &S::table, "a table file");
  bound.choice("leg", &S::leg, {{"LF", 0}, {"RF", 1}}, "a leg").require();
  ASSERT_EQ(bound.schema().specs().size(), hand.specs().size());
  for (std::size_t i = 0; i < hand.specs().size(); ++i) {
    const ParamSpec& a = hand.specs()[i];
    const ParamSpec& b = bound.schema().specs()[i];
    EXPECT_EQ(a.key, b.key);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.required, b.required) << a.key;
    EXPECT_EQ(a.default_text(), b.default_text()) << a.key;
    EXPECT_EQ(a.expectation(), b.expectation()) << a.key;
    EXPECT_EQ(a.default_value.index(), b.default_value.index()) << a.key;
    EXPECT_EQ(a.choices, b.choices);
  }
}

TEST(SettingsSchema, DefaultsComeFromTheStruct) {
  const Example e = example_settings().fill(default_params(example_settings().schema()));
  EXPECT_DOUBLE_EQ(e.sigma_px, 1.5);
  EXPECT_EQ(e.window_px, 9);
  EXPECT_EQ(e.big, 5000000000);
  EXPECT_EQ(e.small, 200);
  EXPECT_TRUE(e.draw);
  EXPECT_EQ(e.name, "first");
  EXPECT_EQ(e.shade, Shade::dark);
  EXPECT_EQ(e.head_rad, (std::vector<double>{0.1, -0.2, 0.3}));
  EXPECT_EQ(e.tags, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(e.table.empty());
  EXPECT_FALSE(e.world.has_value());
  EXPECT_EQ(e.inner.level, 7);
  EXPECT_DOUBLE_EQ(e.inner.gain, 0.25);
}

TEST(SettingsSchema, FillSetsEveryFieldType) {
  Diagnostics d;
  const Example e = fill_from(
      "params: { sigma_px: 0.5, window_px: 15, big: -7000000000, small: 17, draw: false, "
      "name: second, shade: mid, head_rad: [1, 1.5, -1], tags: [x], table: luts/a.lut, "
      "world: w.yaml, level: 3, gain: 2, ratio: 0.25 }\n",
      d, "configs/sub/mem.yaml");
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  EXPECT_DOUBLE_EQ(e.sigma_px, 0.5);
  EXPECT_EQ(e.window_px, 15);
  EXPECT_EQ(e.big, -7000000000);
  EXPECT_EQ(e.small, 17);
  EXPECT_FALSE(e.draw);
  EXPECT_EQ(e.name, "second");
  EXPECT_EQ(e.shade, Shade::mid);
  EXPECT_EQ(e.head_rad, (std::vector<double>{1.0, 1.5, -1.0}));
  EXPECT_EQ(e.tags, (std::vector<std::string>{"x"}));
  EXPECT_EQ(e.table, std::filesystem::path("configs/sub/luts/a.lut"));
  ASSERT_TRUE(e.world.has_value());
  EXPECT_EQ(*e.world, std::filesystem::path("configs/sub/w.yaml"));
  EXPECT_EQ(e.inner.level, 3);
  EXPECT_DOUBLE_EQ(e.inner.gain, 2.0);  // an integer given for a number
  EXPECT_EQ(e.ratio, 0.25f);
}

TEST(SettingsSchema, ChoiceMapsEachWordToItsValue) {
  for (const auto& [word, shade] : std::vector<std::pair<std::string, Shade>>{
           {"light", Shade::light}, {"dark", Shade::dark}, {"mid", Shade::mid}}) {
    Diagnostics d;
    const Example e = fill_from("params: { shade: " + word + " }\n", d);
    EXPECT_FALSE(d.has_errors()) << d.to_string();
    EXPECT_EQ(e.shade, shade) << word;
  }
  // A bad word is the usual config error (the binder adds nothing of its own).
  Diagnostics d;
  fill_from("params: { shade: drak }\n", d);
  ASSERT_EQ(d.error_count(), 1u);
  EXPECT_EQ(d.items()[0].to_string(),
            "mem.yaml:1:18: error: params.shade: 'drak' is not one of light, dark, mid (did you "
            "mean 'dark'?)");
}

TEST(SettingsSchema, IntegerOutsideTheFieldTypeIsRejected) {
  Diagnostics d;
  auto root = load_yaml_text("params: { small: 256 }\n", "mem.yaml", d);
  const ParamSet p = validate_params((*root)["params"], example_settings().schema(), "x");
  EXPECT_FALSE(d.has_errors()) << d.to_string();  // the schema has no range for it
  try {
    example_settings().fill(p);
    FAIL() << "256 was put into a std::uint8_t";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "parameter 'small': 256 does not fit its setting (an integer in [0, 255])");
  }
  root = load_yaml_text("params: { small: -1 }\n", "mem.yaml", d);
  EXPECT_THROW(
      example_settings().fill(validate_params((*root)["params"], example_settings().schema(), "x")),
      std::invalid_argument);
  root = load_yaml_text("params: { small: 255 }\n", "mem.yaml", d);
  EXPECT_EQ(example_settings()
                .fill(validate_params((*root)["params"], example_settings().schema(), "x"))
                .small,
            255);
  struct Narrow {
    int n = 0;
  };
  SettingsSchema<Narrow> s;
  s.integer("n", &Narrow::n, "an int");
  ParamSet big;
  big.set("n", std::int64_t{1} << 40, true);
  EXPECT_THROW(s.fill(big), std::invalid_argument);
}

TEST(SettingsSchema, NestedStructTakesItsDefaultsFromTheEnclosingMember) {
  struct Outer {
    Inner inner{3, 0.75};  // the enclosing struct changes the member's defaults
    int after = 1;
  };
  SettingsSchema<Outer> s;
  s.nested(&Outer::inner, [](SettingsSchema<Inner>& in) {
    in.integer("level", &Inner::level, "inner level").range(0, 10);
    in.number("gain", &Inner::gain, "inner gain");
    in.check([](const Inner& v) {
      if (v.gain > 10.0 * v.level) throw std::invalid_argument("gain too large for level");
    });
  });
  s.integer("after", &Outer::after, "after");
  EXPECT_EQ(s.schema().keys(), (std::vector<std::string>{"level", "gain", "after"}));
  EXPECT_EQ(s.schema().find("level")->default_text(), "3");
  EXPECT_EQ(s.schema().find("gain")->default_text(), "0.75");

  ParamSet p = default_params(s.schema());
  p.set("level", std::int64_t{9}, true);
  p.set("after", std::int64_t{4}, true);
  const Outer o = s.fill(p);
  EXPECT_EQ(o.inner.level, 9);
  EXPECT_DOUBLE_EQ(o.inner.gain, 0.75);
  EXPECT_EQ(o.after, 4);

  p.set("gain", 95.0, true);  // the nested check runs on the filled member
  EXPECT_THROW(s.fill(p), std::invalid_argument);
}

TEST(SettingsSchema, RequiredParameterHasNoDefault) {
  struct S {
    std::vector<std::string> tables;
  };
  SettingsSchema<S> s;
  s.strings("tables", &S::tables, "files").require();
  const ParamSpec& spec = s.schema().specs().front();
  EXPECT_TRUE(spec.required);
  EXPECT_EQ(spec.default_text(), "required");
  Diagnostics d;
  auto root = load_yaml_text("params: {}\n", "mem.yaml", d);
  validate_params((*root)["params"], s.schema(), "x");
  EXPECT_EQ(d.error_count(), 1u);
  root = load_yaml_text("params: { tables: [a, b] }\n", "mem.yaml", d);
  const S filled = s.fill(validate_params((*root)["params"], s.schema(), "x"));
  EXPECT_EQ(filled.tables, (std::vector<std::string>{"a", "b"}));
}

TEST(SettingsSchema, ProgrammerErrorsAreLogicErrors) {
  struct S {
    Shade shade = Shade::mid;
    int a = 0;
    int b = 0;
  };
  SettingsSchema<S> s;
  // The struct's default must be one of the choices.
  EXPECT_THROW(s.choice("shade", &S::shade, {{"light", Shade::light}}, "a shade"),
               std::logic_error);
  s.integer("a", &S::a, "a");
  EXPECT_THROW(s.integer("a", &S::b, "the same key again"), std::logic_error);
}

}  // namespace
}  // namespace pawprint
