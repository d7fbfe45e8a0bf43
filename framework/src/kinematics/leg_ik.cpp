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

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& w) {
  Eigen::Matrix3d k;
  k << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return k;
}

double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

// The angle that rotates `from` into `to` about unit axis `w`, as (cos, sin). Returns false if
// either vector is (nearly) parallel to the axis, where every angle is a solution.
bool rotation_cs(const Eigen::Vector3d& w, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                 double& c, double& s) {
  const Eigen::Vector3d fp = from - w * w.dot(from);
  const Eigen::Vector3d tp = to - w * w.dot(to);
  const double cc = fp.dot(tp);
  const double ss = w.dot(fp.cross(tp));
  const double n = std::sqrt(cc * cc + ss * ss);
  if (!(n > 1e-24)) return false;  // both perpendicular parts below ~1e-12 m
  c = cc / n;
  s = ss / n;
  return true;
}

}  // namespace

double JointLimits::clamp(double q_rad) const {
  if (std::isnan(q_rad)) return std::clamp(0.0, min_rad, max_rad);
  return std::clamp(q_rad, min_rad, max_rad);
}

LegIk::LegIk(const LegSpec& leg, double ball_radius_m) : spec_(leg), ball_radius_m_(ball_radius_m) {
  const std::string who = std::string("leg ") + std::string(leg_name(leg.leg));
  w1_ = leg.joints[0].axis.normalized();
  w2_ = leg.joints[1].axis.normalized();
  w3_ = leg.joints[2].axis.normalized();
  for (int i = 0; i < 3; ++i) {
    p_[i] = leg.joints[i].point_m;
    const Eigen::Vector3d w = leg.joints[i].axis.normalized();
    k1_[i] = cross_matrix(w);
    k2_[i] = k1_[i] * k1_[i];
  }
  ball0_ = leg.ball_centre_m;

  // Closest points of the J1 and J2 axis lines: they must meet for the closed form.
  w12_ = w1_.dot(w2_);
  w1xw2_ = w1_.cross(w2_);
  w1xw2_sq_ = w1xw2_.squaredNorm();
  if (w1xw2_sq_ < 1e-12) throw std::invalid_argument(who + ": the j1 and j2 axes are parallel");
  const Eigen::Vector3d d = p_[1] - p_[0];
  const double denom = 1.0 - w12_ * w12_;
  const double t1 = (w1_.dot(d) - w12_ * w2_.dot(d)) / denom;
  const double t2 = (w12_ * w1_.dot(d) - w2_.dot(d)) / denom;
  const Eigen::Vector3d q1 = p_[0] + t1 * w1_;
  const Eigen::Vector3d q2 = p_[1] + t2 * w2_;
  if ((q1 - q2).norm() > 1e-9) {
    throw std::invalid_argument(who + ": the exact IK needs the j1 and j2 axes to intersect; they " +
                                "pass " + std::to_string((q1 - q2).norm() * 1e3) + " mm apart");
  }
  s_ = 0.5 * (q1 + q2);
  a3_ = p_[2];

  // c(q3) = ball − S at q1 = q2 = 0 = u + kw + cw·cos q3 + sw·sin q3 (Rodrigues about the knee).
  const Eigen::Vector3d w = ball0_ - a3_;
  u_ = a3_ - s_;
  kw_ = w3_ * w3_.dot(w);
  cw_ = w - kw_;
  sw_ = w3_.cross(w);
  u_ += kw_;  // fold the constant part in
  k_ = u_.squaredNorm() + cw_.squaredNorm();
  const double a = 2.0 * u_.dot(cw_);
  const double b = 2.0 * u_.dot(sw_);
  r_ = std::hypot(a, b);
  phi_ = std::atan2(b, a);
  cphi_ = std::cos(phi_);
  sphi_ = std::sin(phi_);
  reach_min_ = std::sqrt(std::max(0.0, k_ - r_));
  reach_max_ = std::sqrt(k_ + r_);

  for (int i = 0; i < 3; ++i) {
    const JointLimits& l = leg.joints[i].limits;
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
    x = p_[i] + r + s[i] * (k1_[i] * r) + (1.0 - c[i]) * (k2_[i] * r);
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

bool LegIk::in_limits_cs(int joint, double c, double s) const {
  if (lim_full_[joint]) return true;
  // q is within half-width of mid ⇔ cos(q − mid) ≥ cos(half): no atan2 needed.
  return c * lim_cmid_[joint] + s * lim_smid_[joint] >= lim_cos_half_[joint];
}

double LegIk::to_angle(int joint, double c, double s) const {
  const JointLimits& l = spec_.joints[joint].limits;
  double q = std::atan2(s, c);
  // The representative nearest the limit interval.
  if (q < l.min_rad - kLimitTolerance) q += kTwoPi * std::ceil((l.min_rad - kLimitTolerance - q) / kTwoPi);
  if (q > l.max_rad + kLimitTolerance) q -= kTwoPi * std::ceil((q - l.max_rad - kLimitTolerance) / kTwoPi);
  return q;
}

int LegIk::candidates(const Eigen::Vector3d& v, double current_q1, double current_q2,
                      double current_q3, Candidate* out, bool clamp_gamma) const {
  const double d2 = v.squaredNorm();
  // q3 from the distance |v| (Paden–Kahan subproblem 3).
  double q3s[2], c3s[2], s3s[2];
  int n3 = 0;
  if (r_ < 1e-15) {
    // |v| does not depend on q3: any q3 (keep the current one) if the distance matches.
    if (std::abs(std::sqrt(d2) - std::sqrt(k_)) > 1e-12 && !clamp_gamma) return 0;
    q3s[0] = current_q3;
    c3s[0] = std::cos(current_q3);
    s3s[0] = std::sin(current_q3);
    n3 = 1;
  } else {
    double x = (d2 - k_) / r_;
    if (std::abs(x) > 1.0 + kReachTolerance && !clamp_gamma) return 0;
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

  int n = 0;
  const double inv = 1.0 / (w12_ * w12_ - 1.0);
  const double w1v = w1_.dot(v);
  for (int k = 0; k < n3; ++k) {
    const Eigen::Vector3d c = u_ + c3s[k] * cw_ + s3s[k] * sw_;
    // (q1, q2) with Rot(w1,q1)·Rot(w2,q2)·c = v (Paden–Kahan subproblem 2).
    const double w2c = w2_.dot(c);
    const double alpha = (w12_ * w2c - w1v) * inv;
    const double beta = (w12_ * w1v - w2c) * inv;
    const double norm2 = 0.5 * (c.squaredNorm() + d2);
    double g2 = (norm2 - alpha * alpha - beta * beta - 2.0 * alpha * beta * w12_) / w1xw2_sq_;
    if (g2 < 0.0) {
      if (g2 < -1e-10 * norm2 && !clamp_gamma) continue;
      g2 = 0.0;
    }
    const double gamma = std::sqrt(g2);
    const int ng = gamma > 0.0 ? 2 : 1;
    for (int g = 0; g < ng; ++g) {
      const Eigen::Vector3d z = alpha * w1_ + beta * w2_ + (g == 0 ? gamma : -gamma) * w1xw2_;
      Candidate& cand = out[n];
      if (!rotation_cs(w2_, c, z, cand.c[1], cand.s[1])) {
        cand.c[1] = std::cos(current_q2);
        cand.s[1] = std::sin(current_q2);
      }
      if (!rotation_cs(w1_, z, v, cand.c[0], cand.s[0])) {
        cand.c[0] = std::cos(current_q1);
        cand.s[0] = std::sin(current_q1);
      }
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
  const int n = candidates(ball_target_m - s_, 0.0, 0.0, 0.0, cands, false);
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
  for (int i = 0; i < 3; ++i) {
    current[i] = spec_.joints[i].limits.clamp(finite_or_zero(current_rad[i]));
  }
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
  const int n = candidates(v, current[0], current[1], current[2], cands, false);

  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  LegAngles best_q = current;
  for (int i = 0; i < n; ++i) {
    const Candidate& cand = cands[i];
    // Cheap tests first: q3 is an angle already, q1 and q2 are (cos, sin) pairs.
    const JointLimits& l3 = spec_.joints[2].limits;
    double q3 = cand.q3;
    if (q3 < l3.min_rad - kLimitTolerance) q3 += kTwoPi * std::ceil((l3.min_rad - kLimitTolerance - q3) / kTwoPi);
    if (q3 > l3.max_rad + kLimitTolerance) q3 -= kTwoPi * std::ceil((q3 - l3.max_rad - kLimitTolerance) / kTwoPi);
    if (!l3.contains(q3, kLimitTolerance)) continue;
    if (!in_limits_cs(1, cand.c[1], cand.s[1]) || !in_limits_cs(0, cand.c[0], cand.s[0])) continue;
    const LegAngles q(to_angle(0, cand.c[0], cand.s[0]), to_angle(1, cand.c[1], cand.s[1]), q3);
    const double dist2 = (q - current).squaredNorm();
    if (dist2 < best_d2) {
      best_d2 = dist2;
      best = i;
      best_q = q;
    }
  }

  if (best >= 0) {
    LegAngles clamped;
    bool moved = false;
    for (int i = 0; i < 3; ++i) {
      clamped[i] = spec_.joints[i].limits.clamp(best_q[i]);
      moved = moved || clamped[i] != best_q[i];
    }
    const Eigen::Vector3d reached =
        moved ? forward(clamped, FootPoint::ball_centre) : forward_cs(cands[best].c, cands[best].s);
    const double residual = (reached - ball).norm();
    if (residual <= 1e-6) {  // a safety net: the algebra above is exact to ~1e-15 m
      result.status = IkStatus::ok;
      result.angles_rad = clamped;
      result.residual_m = residual;
      return result;
    }
  }

  if (n > 0) {
    // Solutions exist but none is inside the limits: report how far the nearest clamped one
    // lands (an upper bound on the distance to what the limits allow).
    result.status = IkStatus::joint_limit;
    double miss = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      LegAngles q;
      for (int j = 0; j < 2; ++j) {
        q[j] = spec_.joints[j].limits.clamp(to_angle(j, cands[i].c[j], cands[i].s[j]));
      }
      q[2] = spec_.joints[2].limits.clamp(to_angle(2, cands[i].c[2], cands[i].s[2]));
      miss = std::min(miss, (forward(q, FootPoint::ball_centre) - ball).norm());
    }
    result.residual_m = miss;
    return result;
  }

  result.status = IkStatus::out_of_reach;
  const double dist = v.norm();
  if (dist > reach_max_ || dist < reach_min_) {
    result.residual_m = dist > reach_max_ ? dist - reach_max_ : reach_min_ - dist;
  } else {
    // The distance is right but the direction is not reachable (too close to the J1 axis):
    // the best approximate solutions bound the distance from above.
    const int m = candidates(v, current[0], current[1], current[2], cands, true);
    double miss = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) miss = std::min(miss, (forward_cs(cands[i].c, cands[i].s) - ball).norm());
    result.residual_m = std::isfinite(miss) ? miss : 0.0;
  }
  return result;
}

}  // namespace pawprint
