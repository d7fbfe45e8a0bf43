// SPDX-License-Identifier: Apache-2.0
// Every file in tests/config_errors/ is a malformed config whose header lists the diagnostics it
// must produce, one `# expect: LINE:COL: error: key.path: message` line each (the file name is
// prepended; `...` matches any text; `# expect: @OTHER.yaml:LINE:COL: ...` is a diagnostic in
// another file, relative to tests/config_errors/). The loader must report exactly those, all at
// once; and `pawprint check` must print them and exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "tool_run.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string file;  // relative to the source dir, as given to the loader
  std::vector<std::string> expected;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

std::vector<Case> cases() {
  std::vector<Case> out;
  const fs::path dir = fs::path(PAWPRINT_SOURCE_DIR) / "tests/config_errors";
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    Case c;
    c.file = "tests/config_errors/" + entry.path().filename().string();
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) {
      const std::string tag = "# expect: ";
      if (line.rfind(tag, 0) != 0) continue;
      const std::string rest = line.substr(tag.size());
      // "@FILE:..." is a diagnostic in another file (e.g. a behaviour definition the config
      // names), relative to this one's folder.
      c.expected.push_back(rest.rfind('@', 0) == 0 ? "tests/config_errors/" + rest.substr(1)
                                                   : c.file + ":" + rest);
    }
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.file < b.file; });
  return out;
}

// `pattern` with "..." as a wildcard.
bool matches(const std::string& text, const std::string& pattern) {
  std::size_t pos = 0, start = 0;
  bool first = true;
  while (true) {
    const std::size_t dots = pattern.find("...", start);
    const std::string part =
        pattern.substr(start, dots == std::string::npos ? std::string::npos : dots - start);
    if (first) {
      if (text.compare(0, part.size(), part) != 0) return false;
      pos = part.size();
      first = false;
    } else if (dots == std::string::npos) {
      return text.size() >= pos + part.size() &&
             text.compare(text.size() - part.size(), part.size(), part) == 0;
    } else {
      const std::size_t found = text.find(part, pos);
      if (found == std::string::npos) return false;
      pos = found + part.size();
    }
    if (dots == std::string::npos) return pos == text.size();
    start = dots + 3;
  }
}

class ConfigErrors : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    fs::current_path(PAWPRINT_SOURCE_DIR);
  }
  void TearDown() override { fs::current_path(previous_); }
  fs::path previous_;
};

TEST_P(ConfigErrors, ReportsExactlyTheExpectedDiagnostics) {
  const Case& c = GetParam();
  ASSERT_FALSE(c.expected.empty()) << c.file << " has no '# expect:' line";
  const Diagnostics d = check_config(c.file);
  std::vector<std::string> got;
  for (const auto& item : d.items()) got.push_back(item.to_string());
  ASSERT_EQ(got.size(), c.expected.size()) << d.to_string();
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_TRUE(matches(got[i], c.expected[i]))
        << "got:      " << got[i] << "\nexpected: " << c.expected[i];
  }
  // Loading reports the same errors and builds nothing.
  SimClock clock;
  try {
    load_pipeline(c.file, clock);
    ADD_FAILURE() << "load_pipeline accepted " << c.file;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics().error_count(), d.error_count());
  }
}

TEST_P(ConfigErrors, PawprintCheckPrintsThemAndExitsTwo) {
  const Case& c = GetParam();
  const test::ToolRun run = test::run_tool("check " + c.file, test::Stderr::merge);
  const std::string& output = run.out;
  EXPECT_EQ(run.code, 2) << output;
  std::vector<std::string> lines;
  std::istringstream stream(output);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  for (const auto& expected : c.expected) {
    const bool found = std::any_of(lines.begin(), lines.end(),
                                   [&](const std::string& l) { return matches(l, expected); });
    EXPECT_TRUE(found) << "missing: " << expected << "\noutput:\n" << output;
  }
}

TEST(ConfigErrorsSuite, HasAtLeastFifteenCases) { EXPECT_GE(cases().size(), 15u); }

TEST(ConfigErrorsSuite, WildcardMatching) {
  EXPECT_TRUE(matches("abc registered: x, y; tail", "abc registered: ...; tail"));
  EXPECT_FALSE(matches("abc registered: x, y; tall", "abc registered: ...; tail"));
  EXPECT_TRUE(matches("exact", "exact"));
  EXPECT_FALSE(matches("exact plus", "exact"));
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = fs::path(info.param.file).stem().string();
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return "f" + name;
}

INSTANTIATE_TEST_SUITE_P(All, ConfigErrors, ::testing::ValuesIn(cases()), case_name);

}  // namespace
}  // namespace pawprint
