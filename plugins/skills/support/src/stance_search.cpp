// SPDX-License-Identifier: Apache-2.0
#include "pawprint/skills/stance_search.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint::skills {

std::optional<JointVector> build_stance(const RobotModel& model, const StanceParams& p,
                                        const JointVector& seed, std::string* why) {
  // Floor in the body frame: normal (−sin p, 0, cos p) (stance.hpp), the body origin
  // body_height_m above it.
  const Eigen::Vector3d n(-std::sin(p.pitch_rad), 0.0, std::cos(p.pitch_rad));
  const Eigen::Vector3d origin = -p.body_height_m * n;
  const Eigen::Vector3d e1 = (Eigen::Vector3d::UnitX() - n.x() * n).normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  const auto floor_x = [&](const Eigen::Vector3d& body) { return (body - origin).dot(e1); };
  JointVector q = seed;
  for (const Leg leg : kAllLegs) {
    const LegSpec& spec = model.leg(leg);
    const double side = is_left(leg) ? 1.0 : -1.0;
    double x = 0.0;
    double y = spec.ball_centre_m.y();
    if (is_front(leg)) {
      x = floor_x(spec.joints[0].point_m) + p.front_x_m;
      y += side * p.front_out_m;
    } else {
      x = -p.hind_x_m;
    }
    const Eigen::Vector3d ball = origin + x * e1 + y * e2 + model.ball_radius_m() * n;
    const IkResult r = model.solve_leg(leg, ball, FootPoint::ball_centre, leg_angles(seed, leg));
    if (!r.ok()) {
      if (why != nullptr) {
        *why = std::string(leg_name(leg)) + ": " + std::string(ik_status_name(r.status));
      }
      return std::nullopt;
    }
    set_leg_angles(q, leg, r.angles_rad);
  }
  return q;
}

StanceSearch search_stances(const RobotModel& model, const SolverLookup& solvers,
                            const StanceSearchOptions& o, const JointVector& seed) {
  StanceSearch out;
  std::vector<StanceParams> all;
  for (double h : o.body_heights_m)
    for (double pitch : o.pitches_rad)
      for (double fx : o.front_x_m)
        for (double fo : o.front_out_m)
          for (double hx : o.hind_x_m) all.push_back(StanceParams{h, pitch, fx, fo, hx});
  out.candidates = all.size();
  ReachZoneOptions coarse = o.zone;
  coarse.cell_m = o.coarse_cell_m;
  coarse.visibility_everywhere = false;
  std::vector<StanceResult> ranked;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (o.progress) o.progress(i, all.size());
    const std::optional<JointVector> q = build_stance(model, all[i], seed);
    if (!q) continue;
    ++out.built;
    const Balance b = compute_balance(model, *q);
    if (b.margin_m < o.balance_margin_m) continue;
    ++out.balanced;
    ReachZone z;
    try {
      z = compute_reach_zone(model, *q, solvers, coarse);
    } catch (const std::invalid_argument&) {
      continue;
    }
    StanceResult r;
    r.params = all[i];
    r.joints = *q;
    r.four_foot_margin_m = b.margin_m;
    r.coarse_min_usable_cm2 = std::min(z.paws[0].usable_cm2, z.paws[1].usable_cm2);
    ranked.push_back(r);
  }
  if (o.progress) o.progress(all.size(), all.size());
  std::sort(ranked.begin(), ranked.end(), [](const StanceResult& a, const StanceResult& b) {
    return a.coarse_min_usable_cm2 > b.coarse_min_usable_cm2;
  });
  // The best few again at fine cells (twice as many as kept: the coarse ranking is approximate).
  const std::size_t fine_n = std::min(ranked.size(), static_cast<std::size_t>(2 * o.keep));
  ReachZoneOptions fine = o.zone;
  fine.cell_m = o.fine_cell_m;
  fine.visibility_everywhere = true;
  for (std::size_t i = 0; i < ranked.size() && out.best.size() < fine_n; ++i) {
    StanceResult& r = ranked[i];
    if (o.transition_from) {
      const PostureTransition t =
          plan_posture_transition(model, *o.transition_from, r.joints, o.transition);
      if (!t.ok()) {
        ++out.no_transition;
        continue;
      }
      r.transition_stages = t.stages;
    }
    const ReachZone z = compute_reach_zone(model, r.joints, solvers, fine);
    for (int k = 0; k < 2; ++k) {
      const PawZone& pz = z.paws[static_cast<std::size_t>(k)];
      r.usable_cm2[k] = pz.usable_cm2;
      r.reachable_cm2[k] = pz.reachable_cm2;
      r.visible_cm2[k] = pz.visible_cm2;
      r.shift_m[k] = pz.balance.shift_m.norm();
    }
    out.best.push_back(r);
  }
  std::sort(out.best.begin(), out.best.end(), [](const StanceResult& a, const StanceResult& b) {
    return a.min_usable_cm2() > b.min_usable_cm2();
  });
  if (out.best.size() > static_cast<std::size_t>(o.keep)) out.best.resize(o.keep);
  return out;
}

}  // namespace pawprint::skills
