// SPDX-License-Identifier: Apache-2.0
// Mapping speed: one pixel → floor point, amortised over a batch of 4096 pixels spread over the
// part of the image that sees the floor. calibration and lookup_table (the committed table, at its
// pose) in the same run, each through FloorMapper::to_floor_batch (one call per batch: the figure
// mapping targets, ≤ 20 ns and ≤ 5 ns per pixel, docs/background.md §10, are about) and through
// to_floor (one virtual
// call and a FloorPoint with its reason string per pixel, as the pipeline maps one detection),
// against a baseline that only reads the batch, and their ratios.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>

#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/lookup_table/table.hpp"
#include "pawprint/runtime/pipeline.hpp"

namespace {

using namespace pawprint;

constexpr int kBatch = 4096;
const HeadAngles kHead{-1.0, 0.0, 0.0};  // the pose of configs/tables/ers7_head_-1.0_0_0.lut

struct Setup {
  SimClock clock;
  std::unique_ptr<Pipeline> calibration, table, table_nearest, table_as_built;
  ViewGeometry view;
  std::vector<Eigen::Vector2d> pixels;
  // Every pixel both mappers map, in row-major (scan) order, a quarter pixel off the centres so
  // the interpolation is exercised: the access pattern of mapping a mask or a whole image.
  std::vector<Eigen::Vector2d> scan;
  Setup() {
    const std::string dir = std::string(PAWPRINT_SOURCE_DIR) + "/configs/";
    calibration = load_pipeline(dir + "map_calibration.yaml", clock);
    table = load_pipeline(dir + "map_lookup_table.yaml", clock);
    // The same table with `interpolation: nearest` (the origin report's per-pixel matrices).
    table_nearest = load_pipeline_text("schema_version: 1\nrobot: {description: " + dir +
                                           "robots/ers7.yaml}\npipeline:\n  detection: "
                                           "{plugin: color_mask}\n  mapping:\n    plugin: "
                                           "lookup_table\n    params: {tables: [" +
                                           dir +
                                           "tables/ers7_head_-1.0_0_0.lut], "
                                           "interpolation: nearest}\n",
                                       "bench_mapping (nearest)", clock);
    // And with `follow_view: false`: the table's points as built, without following the view.
    table_as_built = load_pipeline_text(
        "schema_version: 1\nrobot: {description: " + dir +
            "robots/ers7.yaml}\npipeline:\n  detection: {plugin: color_mask}\n  mapping:\n    "
            "plugin: lookup_table\n    params: {tables: [" +
            dir + "tables/ers7_head_-1.0_0_0.lut], follow_view: false}\n",
        "bench_mapping (as built)", clock);
    JointVector joints = calibration->robot()->default_posture();
    set_head_angles(joints, kHead);
    view = view_geometry(*calibration->robot(), joints, kHead);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 207.0), v(0.0, 159.0);
    while (pixels.size() < kBatch) {
      const Eigen::Vector2d p(u(rng), v(rng));
      // Only pixels both mappers map: the figure is the cost of a floor point.
      if (calibration->mapper()->to_floor(p, view).ok() && table->mapper()->to_floor(p, view).ok())
        pixels.push_back(p);
    }
    for (int v = 0; v < 160; ++v) {
      for (int u = 0; u < 208; ++u) {
        const Eigen::Vector2d p(u + 0.25, v + 0.25);
        if (calibration->mapper()->to_floor(p, view).ok() &&
            table->mapper()->to_floor(p, view).ok())
          scan.push_back(p);
      }
    }
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void run(benchmark::State& state, const FloorMapper* mapper) {
  const Setup& s = setup();
  for (auto _ : state) {
    double sum = 0.0;
    for (const Eigen::Vector2d& p : s.pixels) sum += mapper->to_floor(p, s.view).point_m.x();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kBatch);
}

void run_batch(benchmark::State& state, const FloorMapper* mapper,
               const std::vector<Eigen::Vector2d>& pixels) {
  const Setup& s = setup();
  std::vector<FloorSample> out(pixels.size());
  for (auto _ : state) {
    mapper->to_floor_batch(pixels.data(), pixels.size(), s.view, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pixels.size()));
  state.counters["pixels"] = static_cast<double>(pixels.size());
}
void run_batch(benchmark::State& state, const FloorMapper* mapper) {
  run_batch(state, mapper, setup().pixels);
}

void BM_Calibration(benchmark::State& state) { run_batch(state, setup().calibration->mapper()); }
BENCHMARK(BM_Calibration);

void BM_LookupTable(benchmark::State& state) { run_batch(state, setup().table->mapper()); }
BENCHMARK(BM_LookupTable);

void BM_LookupTable_Nearest(benchmark::State& state) {
  run_batch(state, setup().table_nearest->mapper());
}
BENCHMARK(BM_LookupTable_Nearest);

void BM_LookupTable_AsBuilt(benchmark::State& state) {
  run_batch(state, setup().table_as_built->mapper());
}
BENCHMARK(BM_LookupTable_AsBuilt);

void BM_Calibration_Scan(benchmark::State& state) {
  run_batch(state, setup().calibration->mapper(), setup().scan);
}
BENCHMARK(BM_Calibration_Scan);

void BM_LookupTable_Scan(benchmark::State& state) {
  run_batch(state, setup().table->mapper(), setup().scan);
}
BENCHMARK(BM_LookupTable_Scan);

void BM_Calibration_PerCall(benchmark::State& state) { run(state, setup().calibration->mapper()); }
BENCHMARK(BM_Calibration_PerCall);

void BM_LookupTable_PerCall(benchmark::State& state) { run(state, setup().table->mapper()); }
BENCHMARK(BM_LookupTable_PerCall);

// The table lookup alone (no interface call, no pose match, no FloorPoint).
void BM_LookupTable_CellsOnly(benchmark::State& state) {
  const Setup& s = setup();
  static const lookup_table::LookupTable table = lookup_table::LookupTable::read(
      std::string(PAWPRINT_SOURCE_DIR) + "/configs/tables/ers7_head_-1.0_0_0.lut");
  for (auto _ : state) {
    double sum = 0.0;
    for (const Eigen::Vector2d& p : s.pixels) sum += table.lookup(p.x(), p.y()).x_m;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kBatch);
}
BENCHMARK(BM_LookupTable_CellsOnly);

// Baseline: read the batch and add the pixel coordinates (the loop without the mapping).
void BM_Baseline_ReadPixels(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) {
    double sum = 0.0;
    for (const Eigen::Vector2d& p : s.pixels) {
      benchmark::DoNotOptimize(p);
      sum += p.x();
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kBatch);
}
BENCHMARK(BM_Baseline_ReadPixels);

class Reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const std::string name = r.run_name.function_name;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      if (r.run_type == Run::RT_Aggregate || !ns_.count(name)) {
        // CPU time per iteration in ns (the default unit), per pixel.
        const auto pixels = r.counters.find("pixels");
        ns_[name] = r.GetAdjustedCPUTime() /
                    (pixels != r.counters.end() ? pixels->second.value : double(kBatch));
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print() const {
    auto ns = [&](const char* n) { return ns_.count(n) ? ns_.at(n) : 0.0; };
    auto verdict = [&](const char* n, double target) {
      return !ns_.count(n) ? "not run" : ns(n) <= target ? "met" : "NOT MET";
    };
    std::printf("\nPer pixel (CPU time, to_floor_batch over %d pixels):\n", kBatch);
    std::printf("  calibration   %6.2f ns   target <= 20 ns   %s\n", ns("BM_Calibration"),
                verdict("BM_Calibration", 20.0));
    std::printf("  lookup_table  %6.2f ns   target <= 5 ns    %s\n", ns("BM_LookupTable"),
                verdict("BM_LookupTable", 5.0));
    std::printf("  lookup_table, interpolation: nearest  %6.2f ns   target <= 5 ns    %s\n",
                ns("BM_LookupTable_Nearest"), verdict("BM_LookupTable_Nearest", 5.0));
    std::printf("  lookup_table, follow_view: false  %6.2f ns   (the table's points as built)\n",
                ns("BM_LookupTable_AsBuilt"));
    std::printf("Per pixel, to_floor_batch over the image's floor pixels in scan order:\n");
    std::printf("  calibration   %6.2f ns\n  lookup_table  %6.2f ns\n", ns("BM_Calibration_Scan"),
                ns("BM_LookupTable_Scan"));
    std::printf("Per call of to_floor (FloorPoint with reason text, one virtual call each):\n");
    std::printf("  calibration   %6.2f ns\n  lookup_table  %6.2f ns\n",
                ns("BM_Calibration_PerCall"), ns("BM_LookupTable_PerCall"));
    std::printf("  table cells only %6.2f ns   (LookupTable::lookup, no interface)\n",
                ns("BM_LookupTable_CellsOnly"));
    std::printf("  baseline      %6.2f ns   (read the batch)\n", ns("BM_Baseline_ReadPixels"));
    if (ns("BM_LookupTable") > 0 && ns("BM_Baseline_ReadPixels") > 0) {
      std::printf("Ratios (same run):\n  calibration / lookup_table  %6.2f\n",
                  ns("BM_Calibration") / ns("BM_LookupTable"));
      std::printf("  calibration / baseline      %6.2f\n  lookup_table / baseline     %6.2f\n",
                  ns("BM_Calibration") / ns("BM_Baseline_ReadPixels"),
                  ns("BM_LookupTable") / ns("BM_Baseline_ReadPixels"));
      if (ns("BM_LookupTable_AsBuilt") > 0)
        std::printf(
            "  lookup_table / follow_view: false  %6.2f   (the cost of following the view)\n",
            ns("BM_LookupTable") / ns("BM_LookupTable_AsBuilt"));
    }
  }

 private:
  std::map<std::string, double> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print();
  benchmark::Shutdown();
  return 0;
}
