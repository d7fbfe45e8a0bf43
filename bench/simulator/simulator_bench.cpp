// SPDX-License-Identifier: Apache-2.0
// Speed of the mujoco_sim backend. The headline is BM_ClosedLoop's real_time_factor: 10 simulated
// seconds of the backend driven the way the scheduler drives it (read → grab_frame → write →
// advance_to, every 2 ms physics step), holding the stand, with a 208×160 head frame at the
// 30 Hz camera rate. Arguments: shadows (0/1), MSAA samples. Run single-core with
//   taskset -c 0 ./build/bench/simulator/bench_simulator
// (LP_NUM_THREADS, llvmpipe's render threads, is set to 1 unless already set). On a loaded machine
// the wall-clock figure drops; rtf_cpu divides by this process's CPU time instead.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <ctime>

#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/sim/simulator.hpp"

namespace {

using namespace pawprint;

std::shared_ptr<const RobotModel> robot() {
  static std::shared_ptr<const RobotModel> model = [] {
    Diagnostics d;
    auto m = load_robot_model(default_robot_description_path(), d);
    if (!m) throw std::runtime_error(d.to_string());
    return m;
  }();
  return model;
}

sim::World world() {
  Diagnostics d;
  auto w = sim::load_world(
      std::filesystem::path(PAWPRINT_SOURCE_DIR) / "configs/worlds/grey_floor_red_mark.yaml", d);
  if (!w) throw std::runtime_error(d.to_string());
  return *w;
}

void BM_ClosedLoop(benchmark::State& state) {
  sim::SimOptions o;
  o.shadows = state.range(0) != 0;
  o.msaa_samples = static_cast<int>(state.range(1));
  o.camera_rate_hz = 30.0;
  sim::Simulator s(robot(), world(), o);
  s.render_head();  // create the GL context (≈0.4 s) outside the timed loop
  const JointVector stand = robot()->clamp(robot()->default_posture());
  JointCommand hold;
  for (std::size_t i = 0; i < kJointCount; ++i) hold.target_rad[i] = stand[i];
  constexpr double kSimSeconds = 10.0, kTick = 0.002;
  double wall = 0.0, cpu = 0.0, simulated = 0.0;
  std::int64_t frames = 0;
  for (auto _ : state) {
    s.reset();
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (int k = 1; k * kTick <= kSimSeconds + 1e-9; ++k) {
      benchmark::DoNotOptimize(s.measured_joints());
      benchmark::DoNotOptimize(s.paw_contacts());
      if (auto f = s.take_frame()) ++frames;
      s.command(hold);
      s.advance_to(k * kTick);
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    simulated += s.time_s();
    if (s.fallen()) state.SkipWithError("the robot fell while holding the stand");
  }
  state.counters["real_time_factor"] = simulated / wall;
  // The same per CPU second of this process (all threads): the figure on an unloaded core.
  state.counters["rtf_cpu"] = simulated / cpu;
  state.counters["frames_per_10s"] = static_cast<double>(frames) / state.iterations();
}
BENCHMARK(BM_ClosedLoop)
    ->ArgNames({"shadows", "msaa"})
    ->Args({0, 0})
    ->Args({0, 4})
    ->Args({1, 0})
    ->Args({1, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_HeadRender(benchmark::State& state) {
  sim::SimOptions o;
  o.sky = state.range(2) != 0;
  o.shadows = state.range(0) != 0;
  o.msaa_samples = static_cast<int>(state.range(1));
  o.camera_rate_hz = 0.0;
  sim::Simulator s(robot(), world(), o);
  s.render_head();
  for (auto _ : state) benchmark::DoNotOptimize(s.render_head());
}
BENCHMARK(BM_HeadRender)
    ->ArgNames({"shadows", "msaa", "sky"})
    ->Args({0, 0, 1})
    ->Args({0, 0, 0})
    ->Args({1, 4, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PhysicsStep(benchmark::State& state) {
  sim::SimOptions o;
  o.camera_rate_hz = 0.0;
  sim::Simulator s(robot(), world(), o);
  for (auto _ : state) s.step();
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsStep)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // "One core": llvmpipe would otherwise start a render thread per CPU. Override by setting it.
  setenv("LP_NUM_THREADS", "1", 0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
