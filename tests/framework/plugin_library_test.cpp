// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/plugin_library.hpp"

namespace pawprint {
namespace {

std::string load_error(const std::string& path) {
  try {
    load_plugin_library(path);
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLibrary, GoodLibraryRegistersItsPlugins) {
  const auto names = load_plugin_library(PAWPRINT_EXAMPLE_PLUGIN);
  EXPECT_EQ(names, std::vector<std::string>{"detection/red_centroid"});
  const PluginInfo* info = Registry::instance().find("detection", "red_centroid");
  ASSERT_NE(info, nullptr);
  EXPECT_NE(info->source.find(PAWPRINT_EXAMPLE_PLUGIN), std::string::npos) << info->source;
  // Loading again is a no-op, not a duplicate.
  EXPECT_EQ(load_plugin_library(PAWPRINT_EXAMPLE_PLUGIN), names);

  // And the plugin works: a red block on grey is found at its centre.
  auto detector = Registry::instance().create<Detector>("red_centroid");
  ASSERT_NE(detector, nullptr);
  detector->configure(default_params(info->schema()), PluginContext{});
  CameraFrame frame;
  frame.image = Image::make(40, 30, PixelFormat::rgb8);
  for (auto& b : frame.image.data) b = 100;
  for (int v = 10; v < 20; ++v) {
    for (int u = 5; u < 11; ++u) {
      std::uint8_t* p = frame.image.row(v) + 3 * u;
      p[0] = 230;
      p[1] = p[2] = 20;
    }
  }
  const auto found = detector->detect(frame, nullptr);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_DOUBLE_EQ(found[0].centre_px.x(), 7.5);
  EXPECT_DOUBLE_EQ(found[0].centre_px.y(), 14.5);
  EXPECT_EQ(found[0].pixel_count, 60);
}

TEST(PluginLibrary, MissingFileNamesThePath) {
  const std::string e = load_error("/nonexistent/libnothing.so");
  EXPECT_NE(e.find("/nonexistent/libnothing.so"), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
}

TEST(PluginLibrary, NotALibraryGivesTheLoaderError) {
  const std::string e = load_error(std::string(PAWPRINT_SOURCE_DIR) + "/README.md");
  EXPECT_NE(e.find("README.md"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot load"), std::string::npos) << e;
}

TEST(PluginLibrary, MissingEntryPointIsExplained) {
  const std::string e = load_error(PAWPRINT_TEST_LIB_NO_ENTRY);
  EXPECT_NE(e.find(PAWPRINT_TEST_LIB_NO_ENTRY), std::string::npos) << e;
  EXPECT_NE(e.find("does not export pawprint_plugin_api_version"), std::string::npos) << e;
  EXPECT_NE(e.find("PAWPRINT_PLUGIN_LIBRARY()"), std::string::npos) << e;
  EXPECT_EQ(Registry::instance().find("behavior", "forgetful"), nullptr);
}

TEST(PluginLibrary, WrongApiVersionRegistersNothing) {
  const std::string e = load_error(PAWPRINT_TEST_LIB_WRONG_VERSION);
  EXPECT_NE(e.find(PAWPRINT_TEST_LIB_WRONG_VERSION), std::string::npos) << e;
  EXPECT_NE(e.find("plugin API " + std::to_string(kPluginApiVersion + 41)), std::string::npos) << e;
  EXPECT_EQ(Registry::instance().find("behavior", "from_the_future"), nullptr);
}

TEST(PluginLibrary, DuplicateNameNamesBothSources) {
  const std::string e = load_error(PAWPRINT_TEST_LIB_DUPLICATE);
  EXPECT_NE(e.find(PAWPRINT_TEST_LIB_DUPLICATE), std::string::npos) << e;
  EXPECT_NE(e.find("plugins/behavior/hold_posture/hold_posture.cpp"), std::string::npos) << e;
  EXPECT_EQ(Registry::instance().find("behavior", "hold_posture")->source,
            "plugins/behavior/hold_posture/hold_posture.cpp");
}

}  // namespace
}  // namespace pawprint
