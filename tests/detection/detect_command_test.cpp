// SPDX-License-Identifier: Apache-2.0
// `pawprint detect`: PNG and raw YCbCr input, text and JSON output, --overlay and --mask files,
// exit codes 2 (config error) and 1 (unreadable image).

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pawprint/vision/color.hpp"
#include "pawprint/vision/frame_file.hpp"
#include "pawprint/vision/image_io.hpp"
#include "scene.hpp"
#include "tool_run.hpp"

namespace pawprint {
namespace {

namespace fs = std::filesystem;

using test::ToolRun;

ToolRun run(const std::string& args) {
  return test::run_tool("detect " + args, test::Stderr::capture);
}

class DetectCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pawprint_detect_cmd_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    scenes::SceneSpec spec;
    spec.name = "cli";
    scenes::FlatObject mark;
    mark.at_px = {70.4, 90.7};
    spec.marks.push_back(mark);
    scene_ = scenes::render(spec);
    vision::write_image(dir_ / "mark.png", scene_.rgb);
    CameraFrame frame;
    frame.image = vision::rgb_to_ycbcr_ers7(scene_.rgb);
    frame.timestamp_s = 1.5;
    vision::write_frame_file(dir_ / "mark.pawframe", frame);
    scenes::SceneSpec empty;
    vision::write_image(dir_ / "empty.png", scenes::render(empty).rgb);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string config(const char* name) const {
    return std::string(PAWPRINT_SOURCE_DIR) + "/configs/" + name;
  }
  fs::path dir_;
  scenes::Scene scene_;
};

TEST_F(DetectCommand, FindsTheMarkInPngAndRawFramesWithEitherPlugin) {
  for (const char* cfg : {"detect_color_mask.yaml", "detect_hough_shape.yaml"}) {
    SCOPED_TRACE(cfg);
    const ToolRun r = run("--config " + config(cfg) + " --json " + (dir_ / "mark.png").string() +
                          " " + (dir_ / "mark.pawframe").string() + " --overlay " +
                          (dir_ / "over.png").string() + " --mask " + (dir_ / "mask.png").string());
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["format"], "rgb8");
    EXPECT_EQ(j[1]["format"], "ycbcr_ers7");
    for (const auto& image : j) {
      ASSERT_EQ(image["detections"].size(), 1u) << image.dump();
      const auto& c = image["detections"][0]["centre_px"];
      EXPECT_NEAR(c[0].get<double>(), scene_.truth[0].centre_px.x(), 1.0);
      EXPECT_NEAR(c[1].get<double>(), scene_.truth[0].centre_px.y(), 1.0);
      EXPECT_EQ(image["width"], 208);
    }
    // Several images: one overlay and one mask per image, named after it.
    for (const char* f : {"over_mark_png.png", "over_mark_pawframe.png", "mask_mark_png.png",
                          "mask_mark_pawframe.png"}) {
      ASSERT_TRUE(fs::exists(dir_ / f)) << f;
    }
    const Image overlay = vision::read_frame(dir_ / "over_mark_pawframe.png").image;
    EXPECT_EQ(overlay.width, 3 * 208) << "overlays are enlarged 3× by default";
    const Image mask = vision::read_frame(dir_ / "mask_mark_png.png").image;
    EXPECT_EQ(mask.width, 208);
    int white = 0;
    for (int v = 0; v < mask.height; ++v) {
      for (int u = 0; u < mask.width; ++u) white += mask.row(v)[3 * u] == 255;
    }
    EXPECT_GT(white, 20) << "the mask shows what the detector accepted";
  }
}

TEST_F(DetectCommand, TextOutputAndTheEmptyCase) {
  const ToolRun r =
      run("--config " + config("detect_color_mask.yaml") + " " + (dir_ / "mark.png").string() +
          " " + (dir_ / "empty.png").string() + " --overlay " + (dir_ / "one.png").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("mark.png (208x160 rgb8, color_mask): 1 mark"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#1 centre ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("empty.png (208x160 rgb8, color_mask): no mark"), std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "one_mark_png.png"));
  EXPECT_TRUE(fs::exists(dir_ / "one_empty_png.png"));
}

TEST_F(DetectCommand, ConfigErrorsExitTwoWithTheDiagnostics) {
  const fs::path bad = dir_ / "bad.yaml";
  {
    std::ofstream out(bad);
    out << "schema_version: 1\npipeline:\n  detection:\n    plugin: color_mask\n"
           "    params: { window_px: 8, r_mn: 3 }\n";
  }
  const ToolRun r = run("--config " + bad.string() + " " + (dir_ / "mark.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("window_px must be odd"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("r_mn"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:5"), std::string::npos) << "diagnostics name file and line\n"
                                                         << r.err;

  const fs::path none = dir_ / "none.yaml";
  {
    std::ofstream out(none);
    out << "schema_version: 1\n";
  }
  const ToolRun n = run("--config " + none.string() + " " + (dir_ / "mark.png").string());
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("no pipeline.detection"), std::string::npos) << n.err;
}

TEST_F(DetectCommand, AnUnreadableImageExitsOneAfterTheOthers) {
  {
    std::ofstream out(dir_ / "junk.png");
    out << "not a png";
  }
  const ToolRun r =
      run("--config " + config("detect_color_mask.yaml") + " " + (dir_ / "junk.png").string() +
          " " + (dir_ / "missing.png").string() + " " + (dir_ / "mark.png").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("junk.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("mark.png (208x160 rgb8, color_mask): 1 mark"), std::string::npos)
      << "the readable image is still processed\n"
      << r.out;
}

}  // namespace
}  // namespace pawprint
