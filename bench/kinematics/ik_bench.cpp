// SPDX-License-Identifier: Apache-2.0
// Exact closed-form leg IK vs KDL ChainIkSolverPos_LMA (position-only weights) on the same
// chains, both from the standing seed (the robot description's default posture), over the same
// random reachable in-limit targets (FK of uniform random in-limit angles, fixed seed).
//
// Success: exact — status ok and |FK − target| < 1e-9 m; KDL — |FK − target| < 1e-5 m (its
// default eps) and, separately, that plus every angle inside the joint limits (LMA ignores them).
// BM_IkSpeedRatio times both on the same targets in the same run and reports the ratio.
#include <benchmark/benchmark.h>

#include <chrono>
#include <iostream>
#include <limits>
#include <random>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include "pawprint/kinematics/leg_ik.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace {

using namespace pawprint;

constexpr int kTargets = 4096;

struct LegSetup {
  Leg leg = Leg::LF;
  std::vector<Eigen::Vector3d> targets;
  LegAngles seed = LegAngles::Zero();
  KDL::Chain chain;
};

struct Setup {
  std::shared_ptr<const RobotModel> model;
  std::array<LegSetup, 4> legs;
};

KDL::Vector kv(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    Diagnostics d;
    const std::string path = std::string(PAWPRINT_SOURCE_DIR) + "/configs/robots/ers7.yaml";
    out.model = load_robot_model(path, d);
    if (!out.model) {
      std::cerr << d.to_string();
      std::abort();
    }
    std::mt19937 rng(20240611);
    for (const Leg leg : kAllLegs) {
      LegSetup& ls = out.legs[static_cast<std::size_t>(leg)];
      ls.leg = leg;
      const LegSpec& spec = out.model->leg(leg);
      for (int i = 0; i < kTargets; ++i) {
        LegAngles q;
        for (int k = 0; k < 3; ++k) {
          q[k] = std::uniform_real_distribution<double>(spec.joints[k].limits.min_rad,
                                                        spec.joints[k].limits.max_rad)(rng);
        }
        ls.targets.push_back(out.model->foot_point(leg, q, FootPoint::ball_centre));
      }
      ls.seed = leg_angles(out.model->default_posture(), leg);
      for (const JointSpec& j : spec.joints) {
        ls.chain.addSegment(
            KDL::Segment(KDL::Joint(kv(j.point_m), kv(j.axis), KDL::Joint::RotAxis)));
      }
      ls.chain.addSegment(
          KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(kv(spec.ball_centre_m))));
    }
    return out;
  }();
  return s;
}

bool in_limits(const LegSpec& spec, LegAngles q) {
  for (int k = 0; k < 3; ++k) {
    const JointLimits& l = spec.joints[k].limits;
    q[k] = std::remainder(q[k] - l.min_rad, 2 * M_PI);  // map into one turn from the minimum
    if (q[k] < 0) q[k] += 2 * M_PI;
    if (q[k] > l.max_rad - l.min_rad + 1e-9) return false;
  }
  return true;
}

struct KdlSolver {
  explicit KdlSolver(const KDL::Chain& chain)
      : lma(chain, (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 0, 0, 0).finished()),
        fk(chain),
        seed(3),
        out(3) {}
  // Returns 0 = failed, 1 = converged (outside limits), 2 = converged inside the limits.
  int solve(const LegSpec& spec, const Eigen::Vector3d& target, const LegAngles& s) {
    for (int k = 0; k < 3; ++k) seed(k) = s[k];
    lma.CartToJnt(seed, KDL::Frame(kv(target)), out);
    KDL::Frame f;
    fk.JntToCart(out, f);
    const double err = (Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z()) - target).norm();
    if (!(err < 1e-5)) return 0;
    return in_limits(spec, LegAngles(out(0), out(1), out(2))) ? 2 : 1;
  }
  KDL::ChainIkSolverPos_LMA lma;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::JntArray seed, out;
};

void BM_ExactIk(benchmark::State& state) {
  const Setup& s = setup();
  const LegSetup& ls = s.legs[static_cast<std::size_t>(state.range(0))];
  const LegIk& ik = s.model->leg_ik(ls.leg);
  std::size_t i = 0, ok = 0, n = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& t = ls.targets[i];
    const IkResult r = ik.solve(t, FootPoint::ball_centre, ls.seed);
    benchmark::DoNotOptimize(r);
    ok += r.ok() && r.residual_m < 1e-9;
    ++n;
    i = (i + 1) % ls.targets.size();
  }
  state.SetLabel(std::string(leg_name(ls.leg)));
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(n);
}
BENCHMARK(BM_ExactIk)->DenseRange(0, 3);

// The exact IK alone in batches of 1024 solves over all four legs: the mean, and the best batch
// (the least disturbed by other processes on this shared machine), in ns per solve.
void BM_ExactIkBatches(benchmark::State& state) {
  using clock = std::chrono::steady_clock;
  const Setup& s = setup();
  double total_ns = 0, best = std::numeric_limits<double>::infinity();
  std::size_t n = 0, ok = 0;
  for (auto _ : state) {
    for (const LegSetup& ls : s.legs) {
      const LegIk& ik = s.model->leg_ik(ls.leg);
      for (std::size_t chunk = 0; chunk < ls.targets.size(); chunk += 1024) {
        const auto t0 = clock::now();
        for (std::size_t k = chunk; k < chunk + 1024; ++k) {
          const IkResult r = ik.solve(ls.targets[k], FootPoint::ball_centre, ls.seed);
          benchmark::DoNotOptimize(r);
          ok += r.ok() && r.residual_m < 1e-9;
        }
        const double t = std::chrono::duration<double, std::nano>(clock::now() - t0).count();
        total_ns += t;
        best = std::min(best, t / 1024);
        n += 1024;
      }
    }
  }
  state.counters["ns_per_solve"] = total_ns / static_cast<double>(n);
  state.counters["ns_per_solve_best"] = best;
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(n);
}
BENCHMARK(BM_ExactIkBatches)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_KdlLma(benchmark::State& state) {
  const Setup& s = setup();
  const LegSetup& ls = s.legs[static_cast<std::size_t>(state.range(0))];
  const LegSpec& spec = s.model->leg(ls.leg);
  KdlSolver kdl(ls.chain);
  std::size_t i = 0, converged = 0, inside = 0, n = 0;
  for (auto _ : state) {
    const int r = kdl.solve(spec, ls.targets[i], ls.seed);
    converged += r >= 1;
    inside += r == 2;
    ++n;
    i = (i + 1) % ls.targets.size();
  }
  state.SetLabel(std::string(leg_name(ls.leg)));
  state.counters["success"] = static_cast<double>(converged) / static_cast<double>(n);
  state.counters["success_in_limits"] = static_cast<double>(inside) / static_cast<double>(n);
}
BENCHMARK(BM_KdlLma)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// Both solvers on the same targets, timed in the same iterations: ns per solve and the ratio.
// The machine is shared, so besides the means the best (least disturbed) chunk of 256 exact or
// 16 KDL solves is reported too: `*_best` and `kdl_over_exact_best`.
void BM_IkSpeedRatio(benchmark::State& state) {
  using clock = std::chrono::steady_clock;
  auto ns = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double, std::nano>(b - a).count();
  };
  const Setup& s = setup();
  std::array<std::unique_ptr<KdlSolver>, 4> kdl;
  for (std::size_t l = 0; l < 4; ++l) kdl[l] = std::make_unique<KdlSolver>(s.legs[l].chain);
  double exact_ns = 0, kdl_ns = 0;
  double exact_best = std::numeric_limits<double>::infinity(), kdl_best = exact_best;
  std::size_t exact_n = 0, kdl_n = 0, exact_ok = 0, kdl_ok = 0, kdl_inside = 0, offset = 0;
  for (auto _ : state) {
    for (std::size_t l = 0; l < 4; ++l) {
      const LegSetup& ls = s.legs[l];
      const LegIk& ik = s.model->leg_ik(ls.leg);
      for (std::size_t chunk = 0; chunk < ls.targets.size(); chunk += 256) {
        const auto t0 = clock::now();
        for (std::size_t k = chunk; k < chunk + 256; ++k) {
          const IkResult r = ik.solve(ls.targets[k], FootPoint::ball_centre, ls.seed);
          benchmark::DoNotOptimize(r);
          exact_ok += r.ok() && r.residual_m < 1e-9;
        }
        const double t = ns(t0, clock::now());
        exact_ns += t;
        exact_best = std::min(exact_best, t / 256);
      }
      exact_n += ls.targets.size();
      // KDL is ~100x slower: a rotating window of 64 of the same targets per iteration.
      for (std::size_t chunk = 0; chunk < 64; chunk += 16) {
        const auto t0 = clock::now();
        for (std::size_t k = chunk; k < chunk + 16; ++k) {
          const int r =
              kdl[l]->solve(s.model->leg(ls.leg), ls.targets[(offset + k) % kTargets], ls.seed);
          kdl_ok += r >= 1;
          kdl_inside += r == 2;
        }
        const double t = ns(t0, clock::now());
        kdl_ns += t;
        kdl_best = std::min(kdl_best, t / 16);
      }
      kdl_n += 64;
    }
    offset += 64;
  }
  const double e = exact_ns / static_cast<double>(exact_n);
  const double k = kdl_ns / static_cast<double>(kdl_n);
  state.counters["exact_ns"] = e;
  state.counters["kdl_ns"] = k;
  state.counters["kdl_over_exact"] = k / e;
  state.counters["exact_ns_best"] = exact_best;
  state.counters["kdl_ns_best"] = kdl_best;
  state.counters["kdl_over_exact_best"] = kdl_best / exact_best;
  state.counters["exact_success"] = static_cast<double>(exact_ok) / static_cast<double>(exact_n);
  state.counters["kdl_success"] = static_cast<double>(kdl_ok) / static_cast<double>(kdl_n);
  state.counters["kdl_in_limits"] = static_cast<double>(kdl_inside) / static_cast<double>(kdl_n);
}
BENCHMARK(BM_IkSpeedRatio)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_LegForwardKinematics(benchmark::State& state) {
  const Setup& s = setup();
  const LegIk& ik = s.model->leg_ik(Leg::LF);
  LegAngles q(0.1, 0.2, 0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.forward(q, FootPoint::ball_centre));
    q[2] += 1e-9;
  }
}
BENCHMARK(BM_LegForwardKinematics);

}  // namespace

BENCHMARK_MAIN();
