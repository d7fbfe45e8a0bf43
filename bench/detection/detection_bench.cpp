// SPDX-License-Identifier: Apache-2.0
// Detection speed on 208×160 frames, every figure from this one binary and run, and the ratios the
// project's targets set (docs/background.md §10), printed at the end:
//   color_mask RGB   <= 5× (aim 3×) the time to read every byte of the frame
//   color_mask RGB   >= 5× faster than OpenCV inRange + moments
//   color_mask RGB   >= 50× faster than the straightforward sliding window, k = 9
//   color_mask YCbCr <= color_mask RGB
//   hough_shape      <= 1.5× OpenCV HoughCircles alone on the same frame
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "pawprint/core/errors.hpp"
#include "pawprint/hough_shape/hough_shape_core.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/vision/color.hpp"
#include "pawprint/vision/cv_view.hpp"
#include "reference_color_mask.hpp"
#include "scene.hpp"

namespace {

using namespace pawprint;

// A typical frame: a 3 cm red square 20 cm away on a grey floor, sensor noise.
const CameraFrame& rgb_frame() {
  static const CameraFrame frame = [] {
    scenes::SceneSpec spec;
    spec.name = "bench";
    spec.noise_sigma = 3;
    scenes::FlatObject mark;
    mark.at_px = {101.3, 83.7};
    spec.marks.push_back(mark);
    CameraFrame f;
    f.image = scenes::render(spec).rgb;
    return f;
  }();
  return frame;
}

const CameraFrame& ycbcr_frame() {
  static const CameraFrame frame = [] {
    CameraFrame f;
    f.image = vision::rgb_to_ycbcr_ers7(rgb_frame().image);
    return f;
  }();
  return frame;
}

std::unique_ptr<Detector> make_detector(const std::string& name,
                                        const std::map<std::string, ParamValue>& overrides = {}) {
  const PluginInfo* info = Registry::instance().find(Detector::kStage, name);
  if (info == nullptr)
    throw std::runtime_error("detection plugin '" + name + "' is not registered");
  auto detector = Registry::instance().create<Detector>(name);
  PluginContext context;
  context.instance = "bench";
  context.plugin = name;
  ParamSet params = default_params(info->schema());
  for (const auto& [key, value] : overrides) params.set(key, value, true);
  detector->configure(params, context);
  detector->activate();
  return detector;
}

// The floor: every byte of the frame read once and folded into a sum, compiled like the pixel
// loops of the plugins (same -O3, same AVX2 clone on x86-64).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
std::uint32_t
read_every_byte(const std::uint8_t* __restrict p, std::size_t n) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += p[i];
  return sum;
}

std::uint32_t read_frame(const Image& im) {
  std::uint32_t sum = 0;
  const std::size_t n = static_cast<std::size_t>(row_bytes(im.format, im.width));
  for (int v = 0; v < im.height; ++v) sum += read_every_byte(im.row(v), n);
  return sum;
}

void BM_Floor_ReadEveryByte(benchmark::State& state) {
  const Image& im = rgb_frame().image;
  for (auto _ : state) {
    benchmark::DoNotOptimize(im.data.data());
    std::uint32_t s = read_frame(im);
    benchmark::DoNotOptimize(s);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * im.height * 3 * im.width);
}
BENCHMARK(BM_Floor_ReadEveryByte);

void run_detector(benchmark::State& state, const char* name, const CameraFrame& frame,
                  const std::map<std::string, ParamValue>& overrides = {}) {
  auto detector = make_detector(name, overrides);
  std::size_t found = 0;
  for (auto _ : state) {
    auto d = detector->detect(frame, nullptr);
    found = d.size();
    benchmark::DoNotOptimize(d.data());
  }
  if (found != 1) state.SkipWithError("the benchmark frame should give exactly one detection");
}

void BM_ColorMask_RGB(benchmark::State& state) { run_detector(state, "color_mask", rgb_frame()); }
BENCHMARK(BM_ColorMask_RGB);
void BM_ColorMask_YCbCr(benchmark::State& state) {
  run_detector(state, "color_mask", ycbcr_frame());
}
BENCHMARK(BM_ColorMask_YCbCr);

// What one would write with OpenCV: threshold the frame, take the moments of the mask.
void BM_OpenCV_InRange_Moments(benchmark::State& state) {
  const cv::Mat rgb = vision::as_mat(rgb_frame().image);
  const vision::RgbThresholds t;
  cv::Mat mask;
  for (auto _ : state) {
    cv::inRange(rgb, cv::Scalar(t.r_min, 0, 0), cv::Scalar(255, t.g_max, t.b_max), mask);
    const cv::Moments m = cv::moments(mask, true);
    benchmark::DoNotOptimize(m.m10 / m.m00);
  }
}
BENCHMARK(BM_OpenCV_InRange_Moments);

void BM_Naive_SlidingWindow_k9(benchmark::State& state) {
  color_mask::ColorMaskSettings s;
  s.window_px = 9;
  for (auto _ : state) {
    auto d = reference::color_mask(rgb_frame().image, s);
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_Naive_SlidingWindow_k9)->Unit(benchmark::kMillisecond);

void BM_HoughShape_RGB(benchmark::State& state) { run_detector(state, "hough_shape", rgb_frame()); }
BENCHMARK(BM_HoughShape_RGB);
void BM_HoughShape_YCbCr(benchmark::State& state) {
  run_detector(state, "hough_shape", ycbcr_frame());
}
BENCHMARK(BM_HoughShape_YCbCr);

// With the colour gate off, hough_shape searches the whole frame for shapes.
void BM_HoughShape_RGB_NoGate(benchmark::State& state) {
  run_detector(state, "hough_shape", rgb_frame(), {{"color_gate", false}});
}
BENCHMARK(BM_HoughShape_RGB_NoGate);

// cv::HoughCircles alone, with the plugin's parameters, on the whole frame's blurred redness (the
// plugin's evidence image; the blur and the colour conversion are not charged to it).
void BM_OpenCV_HoughCircles_alone(benchmark::State& state) {
  const hough_shape::HoughShapeSettings defaults;
  const hough_shape::HoughShapeCore core(defaults);
  cv::Mat evidence;
  cv::GaussianBlur(vision::band(ycbcr_frame().image, vision::Band::cr), evidence, cv::Size(5, 5),
                   defaults.blur_sigma_px);
  std::vector<cv::Vec4f> circles;
  for (auto _ : state) {
    core.hough_circles(evidence, circles);
    benchmark::DoNotOptimize(circles.data());
  }
}
BENCHMARK(BM_OpenCV_HoughCircles_alone);

// Collects every run's time so that the ratios can be printed from the same run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      // With repetitions, keep the median; without, the single run.
      const std::string name = r.run_name.function_name;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      if (r.run_type == Run::RT_Aggregate || !times_.count(name)) {
        times_[name] = r.GetAdjustedCPUTime() * to_ns(r.time_unit);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() const {
    std::printf("\nRatios (same run, CPU time; OpenCV limited to one thread like the plugins):\n");
    ratio("color_mask RGB / read every byte", "BM_ColorMask_RGB", "BM_Floor_ReadEveryByte",
          "<=", 5.0);
    ratio("inRange+moments / color_mask RGB", "BM_OpenCV_InRange_Moments", "BM_ColorMask_RGB",
          ">=", 5.0);
    ratio("naive k=9 / color_mask RGB", "BM_Naive_SlidingWindow_k9", "BM_ColorMask_RGB",
          ">=", 50.0);
    ratio("color_mask YCbCr / color_mask RGB", "BM_ColorMask_YCbCr", "BM_ColorMask_RGB", "<=", 1.0);
    ratio("hough_shape RGB / HoughCircles alone", "BM_HoughShape_RGB",
          "BM_OpenCV_HoughCircles_alone", "<=", 1.5);
    ratio("hough_shape YCbCr / HoughCircles alone", "BM_HoughShape_YCbCr",
          "BM_OpenCV_HoughCircles_alone", "<=", 1.5);
    if (times_.count("BM_HoughShape_RGB_NoGate") && times_.count("BM_OpenCV_HoughCircles_alone")) {
      std::printf(
          "  %-42s %8.2f   (no target: the whole frame is searched)\n",
          "hough_shape no colour gate / HoughCircles",
          times_.at("BM_HoughShape_RGB_NoGate") / times_.at("BM_OpenCV_HoughCircles_alone"));
    }
  }

 private:
  static double to_ns(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond:
        return 1;
      case benchmark::kMicrosecond:
        return 1e3;
      case benchmark::kMillisecond:
        return 1e6;
      case benchmark::kSecond:
        return 1e9;
    }
    return 1;
  }
  void ratio(const char* label, const char* a, const char* b, const char* op, double target) const {
    if (!times_.count(a) || !times_.count(b)) {
      std::printf("  %-42s (not measured in this run)\n", label);
      return;
    }
    const double x = times_.at(a) / times_.at(b);
    const bool ok = op[0] == '<' ? x <= target : x >= target;
    std::printf("  %-42s %8.2f   target %s %.1f   %s\n", label, x, op, target,
                ok ? "met" : "NOT MET");
  }
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // Detection runs on the scheduler thread; measure OpenCV the same way. CPU time, not wall time,
  // because the build machines are shared (other compilers preempt the benchmark).
  cv::setNumThreads(1);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
