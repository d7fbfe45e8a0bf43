// SPDX-License-Identifier: Apache-2.0
// Exact closed-form inverse kinematics of a three-revolute leg whose first two axes intersect
// (the ERS-7 rotator and elevator meet at the shoulder/hip point S). Nothing else is assumed: the
// knee axis may sit anywhere (the ERS-7 knee is 9 mm along the J2 axis and 4.7 mm outboard) and
// the foot may be anywhere on the shank (the ball centre is tilted 4.41°/11.54° off the shank).
//
// With v = target − S, rotations about axes through S keep |v|, so
//   1. |v|² = K + A·cos q3 + B·sin q3 gives q3 = φ ± acos((|v|² − K)/√(A²+B²))   (Paden–Kahan 3)
//   2. for each q3, Rot(ω1,q1)·Rot(ω2,q2)·c(q3) = v gives two (q1, q2)             (Paden–Kahan 2)
// That is at most four solutions; the one inside the joint limits closest to the current angles
// (Euclidean distance in joint space) is returned. No iteration anywhere.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

#include "pawprint/core/leg_solver.hpp"
#include "pawprint/kinematics/robot_model.hpp"

#if defined(__GNUC__)
#define PAWPRINT_KINEMATICS_HIDDEN __attribute__((visibility("hidden")))
#else
#define PAWPRINT_KINEMATICS_HIDDEN
#endif

namespace pawprint {

class LegIk {
 public:
  /// Throws std::invalid_argument if the J1 and J2 axes do not intersect (closer than 1e-9 m).
  LegIk(const LegSpec& leg, double ball_radius_m);

  /// See LegSolver::solve. `current_rad` picks the branch; non-finite entries count as 0.
  IkResult solve(const Eigen::Vector3d& target_m, FootPoint point,
                 const LegAngles& current_rad) const;
  /// Forward kinematics of the same chain (ball centre or contact point).
  Eigen::Vector3d forward(const LegAngles& angles_rad, FootPoint point) const;

  /// Every solution of the unconstrained problem for the ball centre (0 to 4, limits ignored).
  /// For tests and tools.
  int all_solutions(const Eigen::Vector3d& ball_target_m, std::array<LegAngles, 4>& out) const;

  const Eigen::Vector3d& intersection_m() const { return s_; }  ///< where J1 and J2 meet
  /// Distance range |ball − S| the leg can take (limits ignored).
  double min_reach_m() const { return reach_min_; }
  double max_reach_m() const { return reach_max_; }

 private:
  struct Candidate {
    double c[3];  // r·cos q1..q3 (q1, q2 unnormalised until chosen; q3 unit)
    double s[3];  // r·sin q1..q3
    double q3;
  };
  enum class Mode {
    all,          // every exact solution, limits ignored
    in_limits,    // only those inside every limit (j3 and j2 are tested before j1 is solved)
    approximate,  // also best-effort ones where none is exact (for out-of-reach residuals)
  };
  // Hidden: not exported from the shared library, so calls from solve() are direct and can be
  // inlined (an exported function in -fPIC code may be interposed, which blocks both).
  PAWPRINT_KINEMATICS_HIDDEN int candidates(const Eigen::Vector3d& v, const LegAngles& current,
                                            Mode mode, Candidate* out) const;
  PAWPRINT_KINEMATICS_HIDDEN Eigen::Vector3d forward_cs(const double* c, const double* s) const;
  PAWPRINT_KINEMATICS_HIDDEN LegAngles exact_angles(const Candidate& c) const;
  // Inline (not exported from the shared library) so the hot loop can inline them.
  bool in_limits_cs(int joint, double c, double s) const {
    // For (c, s) = r·(cos q, sin q): q within half-width of mid ⇔ cos(q − mid) ≥ cos(half)
    // ⇔ t ≥ h·r with t = c·cos mid + s·sin mid, h = cos(half). Squared: no atan2, no sqrt.
    if (lim_full_[joint]) return true;
    const double t = c * lim_cmid_[joint] + s * lim_smid_[joint];
    const double h = lim_cos_half_[joint];
    const double h2r2 = h * h * (c * c + s * s);
    return h >= 0.0 ? (t >= 0.0 && t * t >= h2r2) : (t >= 0.0 || t * t <= h2r2);
  }
  double wrap_into_limits(int joint, double q, double tolerance) const {
    // The representative of q (mod 2π) in [min − tolerance, min − tolerance + 2π).
    const double lo = limits_[joint].min_rad - tolerance;
    if (q < lo || q >= lo + 2.0 * M_PI) q -= 2.0 * M_PI * std::floor((q - lo) / (2.0 * M_PI));
    return q;
  }

  LegSpec spec_;
  double ball_radius_m_ = 0.0;
  std::array<JointLimits, 3> limits_;
  // Axes (zero pose), S = where j1 and j2 meet, and the fixed vectors of the two-axis
  // subproblem: n = w1 × w2, m1 = w2 − (w1·w2) w1, m2 = w1 − (w1·w2) w2, n1 = w1 × n, n2 = n × w2.
  Eigen::Vector3d w1_, w2_, w3_, s_;
  Eigen::Vector3d n_, m1_, m2_, n1_, n2_;
  double w12_ = 0.0, n_sq_ = 0.0, inv_n_sq_ = 0.0, inv_det_ = 0.0;
  // Knee: c(q3) = ball − S at q1 = q2 = 0 = u + cw·cos q3 + sw·sin q3, and
  // |c|² = k + r·cos(q3 − φ).
  Eigen::Vector3d u_, cw_, sw_;
  double k_ = 0.0, r_ = 0.0, inv_r_ = 0.0, cphi_ = 1.0, sphi_ = 0.0, phi_ = 0.0;
  double reach_min_ = 0.0, reach_max_ = 0.0;
  // Limits as cos/sin of the middle and cos(half-width + tolerance): a test on (cos, sin) pairs.
  std::array<double, 3> lim_cmid_{}, lim_smid_{}, lim_cos_half_{};
  std::array<bool, 3> lim_full_{};
  // The forward chain: unit axes and axis points.
  std::array<Eigen::Vector3d, 3> axis_, p_;
  Eigen::Vector3d ball0_;
};

}  // namespace pawprint
