// SPDX-License-Identifier: Apache-2.0
// The robot's own silhouette per frame (kinematics body_shapes.hpp): the whole 208×160 head
// image at the locate pose of behaviors/reach_mark.yaml (reach_crouch, head (−1.30, 0.33, −0.2):
// the left front leg in view), at a pose that sees no part of the robot, and restricted to one
// detection's grown box (what the scheduler's self-occlusion helper computes).
#include <benchmark/benchmark.h>

#include <algorithm>

#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace {

using namespace pawprint;

const RobotModel& model() {
  static const std::shared_ptr<const RobotModel> m =
      load_robot_model_or_throw(std::string(PAWPRINT_SOURCE_DIR) + "/configs/robots/ers7.yaml");
  return *m;
}

void silhouette(benchmark::State& state, const HeadAngles& head, bool one_box) {
  const RobotModel& m = model();
  const JointVector q = m.posture("reach_crouch");
  const PinholeIntrinsics& k = m.camera().intrinsics();
  const std::vector<PixelRect> box = {PixelRect{60, 60, 110, 110}};
  std::size_t robot_px = 0;
  for (auto _ : state) {
    const std::vector<PosedShape> posed = pose_shapes(m, q, head);
    const Silhouette s = shapes_silhouette(posed, m.camera_pose(head), k, k.width_px, k.height_px,
                                           one_box ? &box : nullptr);
    robot_px = static_cast<std::size_t>(std::count(s.mask.begin(), s.mask.end(), 1));
    benchmark::DoNotOptimize(s.mask.data());
  }
  state.counters["robot_px"] = static_cast<double>(robot_px);
}

void BM_SilhouetteLocatePose(benchmark::State& state) {
  silhouette(state, HeadAngles{-1.30, 0.33, -0.2}, false);
}
void BM_SilhouetteLookingAhead(benchmark::State& state) {
  silhouette(state, HeadAngles{0.0, 0.0, 0.0}, false);
}
void BM_SilhouetteOneDetectionBox(benchmark::State& state) {
  silhouette(state, HeadAngles{-1.30, 0.33, -0.2}, true);
}
BENCHMARK(BM_SilhouetteLocatePose);
BENCHMARK(BM_SilhouetteLookingAhead);
BENCHMARK(BM_SilhouetteOneDetectionBox);

}  // namespace

BENCHMARK_MAIN();
