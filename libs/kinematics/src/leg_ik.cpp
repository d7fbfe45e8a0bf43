// SPDX-License-Identifier: Apache-2.0
#include "pawprint/kinematics/leg_ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace pawprint {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
// Angles this close outside a limit count as on it (then they are clamped exactly onto it).
constexpr double kLimitTolerance = 1e-9;
// |cos(q3 − φ)| may exceed 1 by this much from rounding and still count as reachable (at the
// ERS-7's size that is a few picometres of distance).
constexpr double kReachTolerance = 1e-10;

double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

// atan2 to ~1e-5 rad, a few times cheaper than std::atan2. Only used to rank candidates; the
// returned angles always come from std::atan2.
double rough_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  const double a = hi > 0.0 ? lo / hi : 0.0;
  const double a2 = a * a;
  double r = ((-0.0464964749 * a2 + 0.15931422) * a2 - 0.327622764) * a2 * a + a;
  if (ay > ax) r = M_PI_2 - r;
  if (x < 0.0) r = M_PI - r;
  return y < 0.0 ? -r : r;
}

// atan2 through atan of the quotient: about 40% cheaper than glibc's atan2 and as accurate here
// (the quotient's rounding moves atan by at most 0.5 ulp of 1, the π shift by one more).
double exact_atan2(double y, double x) {
  double q = std::atan(y / x);
  if (std::signbit(x)) q += std::signbit(y) ? -M_PI : M_PI;
  return q;
}

// An angle as an unnormalised (cos, sin) pair (r·cos q, r·sin q), r > 0. Sets it and returns
// false when both are ~0 (every angle is a solution): the caller then keeps its current angle.
bool set_cs(double cc, double ss, double& c, double& s) {
  if (!(cc * cc + ss * ss > 1e-48)) return false;  // both perpendicular parts below ~1e-12 m
  c = cc;
  s = ss;
  return true;
}

// Unit (cos, sin) in place.
void normalise(double& c, double& s) {
  const double inv = 1.0 / std::sqrt(c * c + s * s);
  c *= inv;
  s *= inv;
}

}  // namespace

LegIk::LegIk(const LegSpec& leg, double ball_radius_m) : spec_(leg), ball_radius_m_(ball_radius_m) {
  const std::string who = std::string("leg ") + std::string(leg_name(leg.leg));
  for (int i = 0; i < 3; ++i) {
    p_[i] = leg.joints[i].point_m;
    axis_[i] = leg.joints[i].axis.normalized();
    limits_[i] = leg.joints[i].limits;
  }
  w1_ = axis_[0];
  w2_ = axis_[1];
  w3_ = axis_[2];
  ball0_ = leg.ball_centre_m;

  // Closest points of the J1 and J2 axis lines: they must meet for the closed form.
  w12_ = w1_.dot(w2_);
  n_ = w1_.cross(w2_);
  n_sq_ = n_.squaredNorm();
  inv_n_sq_ = 1.0 / n_sq_;
  if (n_sq_ < 1e-12) throw std::invalid_argument(who + ": the j1 and j2 axes are parallel");
  const Eigen::Vector3d d = p_[1] - p_[0];
  const double denom = 1.0 - w12_ * w12_;
  const double t1 = (w1_.dot(d) - w12_ * w2_.dot(d)) / denom;
  const double t2 = (w12_ * w1_.dot(d) - w2_.dot(d)) / denom;
  const Eigen::Vector3d q1 = p_[0] + t1 * w1_;
  const Eigen::Vector3d q2 = p_[1] + t2 * w2_;
  if ((q1 - q2).norm() > 1e-9) {
    throw std::invalid_argument(who +
                                ": the exact IK needs the j1 and j2 axes to intersect; they " +
                                "pass " + std::to_string((q1 - q2).norm() * 1e3) + " mm apart");
  }
  s_ = 0.5 * (q1 + q2);
  m1_ = w2_ - w12_ * w1_;
  m2_ = w1_ - w12_ * w2_;
  n1_ = w1_.cross(n_);
  n2_ = n_.cross(w2_);
  inv_det_ = 1.0 / (w12_ * w12_ - 1.0);

  // c(q3) = ball − S at q1 = q2 = 0 (Rodrigues about the knee axis through p3).
  const Eigen::Vector3d w = ball0_ - p_[2];
  const Eigen::Vector3d kw = w3_ * w3_.dot(w);
  u_ = p_[2] - s_ + kw;
  cw_ = w - kw;
  sw_ = w3_.cross(w);
  k_ = u_.squaredNorm() + cw_.squaredNorm();  // cw ⟂ sw, both ⟂ w3
  const double a = 2.0 * u_.dot(cw_);
  const double b = 2.0 * u_.dot(sw_);
  r_ = std::hypot(a, b);
  inv_r_ = r_ > 0.0 ? 1.0 / r_ : 0.0;
  phi_ = std::atan2(b, a);
  cphi_ = std::cos(phi_);
  sphi_ = std::sin(phi_);
  reach_min_ = std::sqrt(std::max(0.0, k_ - r_));
  reach_max_ = std::sqrt(k_ + r_);

  for (int i = 0; i < 3; ++i) {
    const JointLimits& l = limits_[i];
    const double mid = 0.5 * (l.min_rad + l.max_rad);
    const double half = 0.5 * (l.max_rad - l.min_rad) + kLimitTolerance;
    lim_cmid_[i] = std::cos(mid);
    lim_smid_[i] = std::sin(mid);
    lim_cos_half_[i] = std::cos(half);
    lim_full_[i] = half >= M_PI;
  }
}

Eigen::Vector3d LegIk::forward_cs(const double* c, const double* s) const {
  Eigen::Vector3d x = ball0_;
  for (int i = 2; i >= 0; --i) {
    const Eigen::Vector3d r = x - p_[i];
    const Eigen::Vector3d wr = axis_[i].cross(r);
    x = p_[i] + r + s[i] * wr + (1.0 - c[i]) * axis_[i].cross(wr);
  }
  return x;
}

Eigen::Vector3d LegIk::forward(const LegAngles& angles_rad, FootPoint point) const {
  double c[3], s[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = std::cos(angles_rad[i]);
    s[i] = std::sin(angles_rad[i]);
  }
  Eigen::Vector3d x = forward_cs(c, s);
  if (point == FootPoint::contact) x.z() -= ball_radius_m_;
  return x;
}

LegAngles LegIk::exact_angles(const Candidate& c) const {
  return LegAngles(wrap_into_limits(0, exact_atan2(c.s[0], c.c[0]), kLimitTolerance),
                   wrap_into_limits(1, exact_atan2(c.s[1], c.c[1]), kLimitTolerance),
                   wrap_into_limits(2, c.q3, kLimitTolerance));
}

int LegIk::candidates(const Eigen::Vector3d& v, const LegAngles& current, Mode mode,
                      Candidate* out) const {
  const bool filter = mode == Mode::in_limits;
  const bool approximate = mode == Mode::approximate;
  const double d2 = v.squaredNorm();

  // q3 from the distance |v| (Paden–Kahan subproblem 3): |c(q3)|² = k + r·cos(q3 − φ).
  double q3s[2], c3s[2], s3s[2];
  int n3 = 0;
  if (r_ < 1e-15) {
    // |v| does not depend on q3: any q3 (keep the current one) if the distance matches.
    if (std::abs(std::sqrt(d2) - std::sqrt(k_)) > 1e-12 && !approximate) return 0;
    q3s[0] = current[2];
    c3s[0] = std::cos(current[2]);
    s3s[0] = std::sin(current[2]);
    n3 = 1;
  } else {
    double x = (d2 - k_) * inv_r_;
    if (std::abs(x) > 1.0 + kReachTolerance && !approximate) return 0;
    x = std::clamp(x, -1.0, 1.0);
    const double beta = std::acos(x);
    const double sb = std::sqrt(std::max(0.0, 1.0 - x * x));
    q3s[0] = phi_ + beta;
    c3s[0] = cphi_ * x - sphi_ * sb;
    s3s[0] = sphi_ * x + cphi_ * sb;
    n3 = 1;
    if (sb > 0.0) {
      q3s[1] = phi_ - beta;
      c3s[1] = cphi_ * x + sphi_ * sb;
      s3s[1] = sphi_ * x - cphi_ * sb;
      n3 = 2;
    }
  }

  // (q1, q2) with Rot(w1,q1)·Rot(w2,q2)·c = v (Paden–Kahan subproblem 2). With
  // z = Rot(w2,q2)·c = α·w1 + β·w2 ± γ·n, the two rotations reduce to scalar products.
  const double w1v = w1_.dot(v);
  const double v1 = v.dot(m1_), v2 = v.dot(n_), v4 = v.dot(n1_);
  int n = 0;
  for (int k = 0; k < n3; ++k) {
    // Outside the knee limits nothing else matters here; solve() asks again (Mode::all) to tell
    // joint_limit from out_of_reach when no candidate is left.
    if (filter &&
        !limits_[2].contains(wrap_into_limits(2, q3s[k], kLimitTolerance), kLimitTolerance)) {
      continue;
    }
    const Eigen::Vector3d c = u_ + c3s[k] * cw_ + s3s[k] * sw_;
    const double w2c = w2_.dot(c);
    const double alpha = (w12_ * w2c - w1v) * inv_det_;
    const double beta = (w12_ * w1v - w2c) * inv_det_;
    const double norm2 = 0.5 * (c.squaredNorm() + d2);
    double g2 = (norm2 - alpha * alpha - beta * beta - 2.0 * alpha * beta * w12_) * inv_n_sq_;
    if (g2 < 0.0) {
      if (g2 < -1e-10 * norm2 && !approximate) continue;
      g2 = 0.0;
    }
    const double gamma = std::sqrt(g2);
    const double a1 = c.dot(m2_), a2 = c.dot(n_), b2 = c.dot(n2_);
    for (int g = 0; g < (gamma > 0.0 ? 2 : 1); ++g) {
      const double gs = g == 0 ? gamma : -gamma;
      Candidate& cand = out[n];
      if (!set_cs(alpha * a1 + gs * a2, alpha * a2 + gs * b2, cand.c[1], cand.s[1])) {
        cand.c[1] = std::cos(current[1]);
        cand.s[1] = std::sin(current[1]);
      }
      if (filter && !in_limits_cs(1, cand.c[1], cand.s[1])) continue;
      if (!set_cs(beta * v1 + gs * v2, beta * v2 + gs * v4, cand.c[0], cand.s[0])) {
        cand.c[0] = std::cos(current[0]);
        cand.s[0] = std::sin(current[0]);
      }
      if (filter && !in_limits_cs(0, cand.c[0], cand.s[0])) continue;
      cand.c[2] = c3s[k];
      cand.s[2] = s3s[k];
      cand.q3 = q3s[k];
      ++n;
    }
  }
  return n;
}

int LegIk::all_solutions(const Eigen::Vector3d& ball_target_m,
                         std::array<LegAngles, 4>& out) const {
  Candidate cands[4];
  const int n = candidates(ball_target_m - s_, LegAngles::Zero(), Mode::all, cands);
  for (int i = 0; i < n; ++i) {
    out[i] = LegAngles(std::atan2(cands[i].s[0], cands[i].c[0]),
                       std::atan2(cands[i].s[1], cands[i].c[1]),
                       std::atan2(cands[i].s[2], cands[i].c[2]));
  }
  return n;
}

IkResult LegIk::solve(const Eigen::Vector3d& target_m, FootPoint point,
                      const LegAngles& current_rad) const {
  IkResult result;
  LegAngles current;
  for (int i = 0; i < 3; ++i) current[i] = limits_[i].clamp(finite_or_zero(current_rad[i]));
  result.angles_rad = current;
  if (!target_m.allFinite()) {
    result.status = IkStatus::out_of_reach;
    result.residual_m = std::numeric_limits<double>::infinity();
    return result;
  }
  Eigen::Vector3d ball = target_m;
  if (point == FootPoint::contact) ball.z() += ball_radius_m_;
  const Eigen::Vector3d v = ball - s_;

  Candidate cands[4];
  const int n = candidates(v, current, Mode::in_limits, cands);
  if (n > 0) {
    // Closest to the current angles (Euclidean in joint space), ranked on cheap angles.
    int best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n && n > 1; ++i) {
      // The rough angles may sit up to 1e-5 rad outside a limit: wrap with room for that.
      const double e0 =
          wrap_into_limits(0, rough_atan2(cands[i].s[0], cands[i].c[0]), 1e-4) - current[0];
      const double e1 =
          wrap_into_limits(1, rough_atan2(cands[i].s[1], cands[i].c[1]), 1e-4) - current[1];
      const double e2 = wrap_into_limits(2, cands[i].q3, kLimitTolerance) - current[2];
      const double d2 = e0 * e0 + e1 * e1 + e2 * e2;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    const LegAngles q = exact_angles(cands[best]);
    LegAngles clamped;
    bool moved = false;
    for (int i = 0; i < 3; ++i) {
      clamped[i] = limits_[i].clamp(q[i]);
      moved = moved || clamped[i] != q[i];
    }
    Candidate& w = cands[best];
    normalise(w.c[0], w.s[0]);  // only the winner needs unit pairs (for its FK)
    normalise(w.c[1], w.s[1]);
    const Eigen::Vector3d reached =
        moved ? forward(clamped, FootPoint::ball_centre) : forward_cs(w.c, w.s);
    const double residual = (reached - ball).norm();
    if (residual <= 1e-6) {  // a safety net: the algebra above is exact to ~1e-15 m
      result.status = IkStatus::ok;
      result.angles_rad = clamped;
      result.residual_m = residual;
      return result;
    }
  }

  const int m = candidates(v, current, Mode::all, cands);
  if (m > 0) {
    // Solutions exist but none is inside the limits: report how far the nearest clamped one
    // lands (an upper bound on the distance to what the limits allow).
    result.status = IkStatus::joint_limit;
    double miss = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      LegAngles q = exact_angles(cands[i]);
      for (int j = 0; j < 3; ++j) q[j] = limits_[j].clamp(q[j]);
      miss = std::min(miss, (forward(q, FootPoint::ball_centre) - ball).norm());
    }
    result.residual_m = std::isfinite(miss) ? miss : 0.0;
    return result;
  }

  result.status = IkStatus::out_of_reach;
  const double dist = v.norm();
  if (dist > reach_max_ || dist < reach_min_) {
    result.residual_m = dist > reach_max_ ? dist - reach_max_ : reach_min_ - dist;
  } else {
    // The distance is right but the direction is not reachable (too close to the J1 axis):
    // the best approximate solutions bound the distance from above.
    const int a = candidates(v, current, Mode::approximate, cands);
    double miss = std::numeric_limits<double>::infinity();
    for (int i = 0; i < a; ++i) {
      normalise(cands[i].c[0], cands[i].s[0]);
      normalise(cands[i].c[1], cands[i].s[1]);
      miss = std::min(miss, (forward_cs(cands[i].c, cands[i].s) - ball).norm());
    }
    result.residual_m = std::isfinite(miss) ? miss : 0.0;
  }
  return result;
}

}  // namespace pawprint
