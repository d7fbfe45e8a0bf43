// SPDX-License-Identifier: Apache-2.0
#include "pawprint/skills/posture_transition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/skills/reach_path.hpp"

namespace pawprint::skills {

namespace {

constexpr std::size_t idx(Leg leg) { return static_cast<std::size_t>(leg); }

std::string fmt_mm(Leg leg, double m) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s %.1f mm", std::string(leg_name(leg)).c_str(), m * 1e3);
  return buf;
}

Eigen::Isometry3d frame_of(const FloorFrame& f) {
  Eigen::Matrix3d m;
  m.row(0) = f.e1.transpose();
  m.row(1) = f.e2.transpose();
  m.row(2) = f.normal.transpose();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = m;
  t.translation() = -m * f.origin;
  return t;
}

/// Mean of the front contacts, horizontal (world).
Eigen::Vector2d front_mean(const std::array<Eigen::Vector3d, 4>& world_contacts) {
  return 0.5 * (world_contacts[idx(Leg::LF)] + world_contacts[idx(Leg::RF)]).head<2>();
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = qa.slerp(s, qb).toRotationMatrix();
  t.translation() = a.translation() + s * (b.translation() - a.translation());
  return t;
}

/// Solves every leg at fraction s of a phase; false (and which leg) if a leg's IK fails.
bool solve_phase(const RobotModel& model, const TransitionPhase& p, double s,
                 const JointVector& seed, JointVector& out, std::string* why) {
  out = seed;
  const Eigen::Isometry3d body_from_world = interpolate(p.body_from, p.body_to, s).inverse();
  for (Leg leg : kAllLegs) {
    const auto i = idx(leg);
    const Eigen::Vector3d ball = p.balls_from[i] + s * (p.balls_to[i] - p.balls_from[i]);
    const IkResult r =
        model.solve_leg(leg, body_from_world * ball, FootPoint::ball_centre, leg_angles(seed, leg));
    if (!r.ok()) {
      if (why) {
        *why = std::string(leg_name(leg)) + " " + std::string(ik_status_name(r.status));
      }
      return false;
    }
    set_leg_angles(out, leg, r.angles_rad);
  }
  return true;
}

double max_leg_change(const JointVector& a, const JointVector& b, std::size_t& joint) {
  double worst = 0.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (leg_joints()[j] && std::fabs(a[j] - b[j]) > worst) {
      worst = std::fabs(a[j] - b[j]);
      joint = j;
    }
  }
  return worst;
}

/// Solves from fraction s0 (joints q0) to s1; where one step changes a joint by more than
/// kMaxJointStepRad the interval is halved (a nearly straight leg turns fast for a small
/// motion), down to 1/256 of it: a jump that remains is a change of IK branch.
constexpr double kMaxJointStepRad = 0.05;
bool walk(const RobotModel& model, const TransitionPhase& p, double s0, const JointVector& q0,
          double s1, int depth, JointVector& q1, std::string& failure) {
  std::string why;
  if (!solve_phase(model, p, s1, q0, q1, &why)) {
    failure = p.label + ": " + why;
    return false;
  }
  std::size_t j = 0;
  if (max_leg_change(q0, q1, j) <= kMaxJointStepRad) return true;
  if (depth >= 8) {
    char buf[160];
    std::snprintf(buf, sizeof buf, ": the IK changes branch (%s jumps %.3f → %.3f rad at %.0f %%)",
                  std::string(joint_name(static_cast<JointId>(j))).c_str(), q0[j], q1[j],
                  100.0 * s1);
    failure = p.label + buf;
    return false;
  }
  const double mid = 0.5 * (s0 + s1);
  JointVector qm;
  return walk(model, p, s0, q0, mid, depth + 1, qm, failure) &&
         walk(model, p, mid, qm, s1, depth + 1, q1, failure);
}

/// Builds the phase from `start` (joints at its beginning) and checks it along its length: every
/// leg solvable inside its limits at points `check_step_m` apart (in body and ball travel), and
/// no IK branch change (walk). Fills joints_from and joints_to.
bool check_phase(const RobotModel& model, TransitionPhase& p, const JointVector& start,
                 const TransitionOptions& o, std::string& failure) {
  p.joints_from = start;
  double travel =
      (p.body_to.translation() - p.body_from.translation()).norm() +
      0.1 * Eigen::AngleAxisd(p.body_from.linear().transpose() * p.body_to.linear()).angle();
  for (std::size_t i = 0; i < 4; ++i)
    travel = std::max(travel, (p.balls_to[i] - p.balls_from[i]).norm());
  const int n = std::max(2, static_cast<int>(std::ceil(travel / o.check_step_m)));
  JointVector q = start;
  for (int k = 1; k <= n; ++k) {
    JointVector next;
    if (!walk(model, p, static_cast<double>(k - 1) / n, q, static_cast<double>(k) / n, 0, next,
              failure))
      return false;
    q = next;
  }
  p.joints_to = q;
  return true;
}

JointVector with_non_leg(const JointVector& legs, const JointVector& others) {
  JointVector q = others;
  for (Leg leg : kAllLegs) set_leg_angles(q, leg, leg_angles(legs, leg));
  return q;
}

/// Builds the plan phase by phase; a stage that fails leaves the state as it was.
struct Planner {
  const RobotModel& model;
  PostureTransition& t;
  const TransitionOptions& o;
  JointVector q;
  Eigen::Isometry3d body;
  std::array<Eigen::Vector3d, 4> balls;
  std::string failure;

  bool add(TransitionPhase p) {
    if (!check_phase(model, p, q, o, failure)) return false;
    q = p.joints_to;
    body = p.body_to;
    balls = p.balls_to;
    t.phases.push_back(std::move(p));
    return true;
  }

  bool body_move(const std::string& label, const Eigen::Isometry3d& to_body,
                 const std::array<Eigen::Vector3d, 4>& to_balls) {
    if ((to_body.translation() - body.translation()).norm() < 1e-9 &&
        to_body.linear().isApprox(body.linear(), 1e-12)) {
      bool same = true;
      for (std::size_t i = 0; i < 4; ++i) same = same && (to_balls[i] - balls[i]).norm() < 1e-9;
      if (same) return true;
    }
    TransitionPhase p;
    p.label = label;
    p.body_from = body;
    p.body_to = to_body;
    p.balls_from = balls;
    p.balls_to = to_balls;
    p.moves_body = true;
    return add(std::move(p));
  }

  /// Body to `step_body` (feet planted), then every foot in `targets` (floor points) steps there,
  /// one at a time: weight shift, lift → carry → place, shift back.
  bool stage(const std::string& suffix, const Eigen::Isometry3d& step_body,
             const std::array<Eigen::Vector3d, 4>& targets, const std::array<bool, 4>& steps) {
    const double r = model.ball_radius_m();
    if (!body_move("body to the step pose" + suffix, step_body, balls)) return false;
    for (Leg leg : kAllLegs) {
      if (!steps[idx(leg)]) continue;
      const std::string name(leg_name(leg));
      // Weight off the foot: the body translation shift_for_lift finds from here.
      const LiftShift shift = shift_for_lift(model, q, leg, o.margin_m, o.max_lower_m);
      if (!shift.ok()) {
        failure = name + " cannot be lifted: " + shift.reason;
        return false;
      }
      double& m = t.min_margin_m[idx(leg)];
      m = m > 0.0 ? std::min(m, shift.margin_after_m) : shift.margin_after_m;
      const Eigen::Isometry3d before = body;
      Eigen::Isometry3d shifted = body;
      shifted.translation() += body.linear() * shift.shift_m;
      if (!body_move("shift off " + name + suffix, shifted, balls)) return false;
      // Lift, carry, place: the reach path of that leg (its exact IK), no press.
      const ModelLegSolver solver(model, leg);
      ReachPathRequest request;
      request.start_rad = leg_angles(q, leg);
      const Eigen::Isometry3d body_from_world = body.inverse();
      request.floor_normal = body_from_world.linear() * Eigen::Vector3d::UnitZ();
      request.target_m = body_from_world * targets[idx(leg)];
      request.ball_radius_m = r;
      request.lift_m = o.lift_m;
      request.min_lift_m = o.min_lift_m;
      request.press_m = 0.0;
      request.check_step_m = o.check_step_m;
      const ReachPath path = plan_reach_path(solver, request);
      if (!path.ok()) {
        failure = name + " cannot step: " + path.failure;
        return false;
      }
      for (std::size_t k = 0; k < path.waypoints_m.size(); ++k) {
        TransitionPhase p;
        p.label = std::string(reach_segment_name(k)) + " " + name + suffix;
        p.body_from = p.body_to = body;
        p.balls_from = p.balls_to = balls;
        p.balls_to[idx(leg)] = body * path.waypoints_m[k];
        if (!add(std::move(p))) return false;
      }
      if (!body_move("shift back onto " + name + suffix, before, balls)) return false;
    }
    return true;
  }
};

/// The plan in `stages` stages (1: the single-step plan). Stage j (1..k) makes its steps at a
/// body pose between the stage poses (j-1)/k and j/k of start → target (tried at 1, 3/4, 1/2, 1/4,
/// 0 of that interval, the first that works), each stepping foot going to the point j/k of its
/// way; then the body moves to the target pose with all feet planted. Fills t.phases and
/// t.step_pose_fraction (of the last stage, as a fraction of the whole way).
bool plan_in_stages(const RobotModel& model, PostureTransition& t, const JointVector& from,
                    const JointVector& to, int stages, const TransitionOptions& o,
                    std::string& failure) {
  t.phases.clear();
  t.min_margin_m = {};
  t.stages = stages;
  const double r = model.ball_radius_m();
  Planner pl{model, t, o, with_non_leg(from, to), t.body_start, {}, {}};
  for (Leg leg : kAllLegs)
    pl.balls[idx(leg)] = t.feet[idx(leg)].from_m + r * Eigen::Vector3d::UnitZ();
  std::array<bool, 4> steps{};
  for (Leg leg : kAllLegs) steps[idx(leg)] = t.feet[idx(leg)].steps;
  for (int j = 1; j <= stages; ++j) {
    std::array<Eigen::Vector3d, 4> targets;
    const double f = static_cast<double>(j) / stages;
    for (Leg leg : kAllLegs) {
      const FootTarget& foot = t.feet[idx(leg)];
      targets[idx(leg)] = foot.from_m + f * (foot.to_m - foot.from_m);
    }
    char suffix[32] = "";
    if (stages > 1) std::snprintf(suffix, sizeof suffix, " (stage %d/%d)", j, stages);
    std::string failures;
    bool done = false;
    for (const double lambda : {1.0, 0.75, 0.5, 0.25, 0.0}) {
      const double along = (j - 1 + lambda) / stages;
      const std::size_t n_phases = t.phases.size();
      const JointVector q = pl.q;
      const Eigen::Isometry3d body = pl.body;
      const auto balls = pl.balls;
      const auto margins = t.min_margin_m;
      pl.failure.clear();
      if (pl.stage(suffix, interpolate(t.body_start, t.body_target, along), targets, steps)) {
        t.step_pose_fraction = along;
        done = true;
        break;
      }
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s%.0f %% of the way: ", failures.empty() ? "" : "; ",
                    along * 100.0);
      failures += buf + pl.failure;
      t.phases.resize(n_phases);
      pl.q = q;
      pl.body = body;
      pl.balls = balls;
      t.min_margin_m = margins;
    }
    if (!done) {
      failure = stages > 1 ? "stage " + std::to_string(j) + ": " + failures : failures;
      return false;
    }
  }
  std::array<Eigen::Vector3d, 4> goal;
  for (Leg leg : kAllLegs) goal[idx(leg)] = t.feet[idx(leg)].to_m + r * Eigen::Vector3d::UnitZ();
  pl.failure.clear();
  if (!pl.body_move("body to the target pose", t.body_target, goal)) {
    failure = pl.failure;
    return false;
  }
  // The last point is the target posture itself (the IK may differ from it by rounding only).
  double off = 0.0;
  for (std::size_t jj = 0; jj < kJointCount; ++jj) {
    if (leg_joints()[jj]) off = std::max(off, std::fabs(pl.q[jj] - to[jj]));
  }
  if (off > 1e-6) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "the plan ends %.4f rad from the target posture", off);
    failure = buf;
    return false;
  }
  if (!t.phases.empty()) t.phases.back().joints_to = to;
  return true;
}

}  // namespace

Eigen::Isometry3d world_from_body(const RobotModel& model, const JointVector& joints) {
  return frame_of(floor_frame(compute_stance(model, joints).floor));
}

std::array<double, 4> joint_path_slides(const RobotModel& model, const JointVector& from,
                                        const JointVector& to, int samples) {
  std::array<double, 4> slide{};
  std::array<Eigen::Vector2d, 4> prev;
  std::array<bool, 4> prev_on{};
  samples = std::max(samples, 2);
  for (int k = 0; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    JointVector q = from;
    for (std::size_t j = 0; j < kJointCount; ++j) q[j] = from[j] + s * (to[j] - from[j]);
    const Stance st = compute_stance(model, q);
    const Eigen::Isometry3d w = frame_of(floor_frame(st.floor));
    std::array<Eigen::Vector3d, 4> contacts;
    for (Leg leg : kAllLegs) contacts[idx(leg)] = w * st.contact_m[idx(leg)];
    const Eigen::Vector2d anchor = front_mean(contacts);
    for (Leg leg : kAllLegs) {
      const auto i = idx(leg);
      const Eigen::Vector2d p = contacts[i].head<2>() - anchor;
      const bool on = st.clearance_m[i] < kOnFloorClearanceM;
      if (k > 0 && on && prev_on[i]) slide[i] += (p - prev[i]).norm();
      prev[i] = p;
      prev_on[i] = on;
    }
  }
  return slide;
}

std::string describe_slides(const std::array<double, 4>& slides_m, double tolerance_m) {
  std::string out;
  for (Leg leg : kAllLegs) {
    if (slides_m[idx(leg)] <= tolerance_m) continue;
    out += (out.empty() ? "" : ", ") + fmt_mm(leg, slides_m[idx(leg)]);
  }
  return out;
}

JointVector PostureTransition::joints_at(const RobotModel& model, std::size_t phase, double s,
                                         const JointVector& seed) const {
  const TransitionPhase& p = phases.at(phase);
  if (s >= 1.0) return p.joints_to;
  JointVector out;
  JointVector base = p.joints_to;
  for (Leg leg : kAllLegs) set_leg_angles(base, leg, leg_angles(seed, leg));
  std::string why;
  if (!solve_phase(model, p, std::max(0.0, s), base, out, &why)) {
    // Keep the legs that failed where they were (the plan was checked, so this is rounding).
    return base;
  }
  return out;
}

std::string PostureTransition::summary() const {
  std::string steps, planted;
  for (const FootTarget& f : feet) {
    std::string& list = f.steps ? steps : planted;
    list += (list.empty() ? "" : ", ") + fmt_mm(f.leg, f.distance_m);
  }
  std::string each;
  if (stages > 1) each = " in " + std::to_string(stages) + " steps each";
  return (steps.empty() ? std::string("no step") : "steps " + steps + each) +
         (planted.empty() ? "" : " (planted: " + planted + ")");
}

PostureTransition plan_posture_transition(const RobotModel& model, const JointVector& from,
                                          const JointVector& to, const TransitionOptions& o) {
  PostureTransition t;
  const Stance s0 = compute_stance(model, from);
  const Stance s1 = compute_stance(model, to);
  for (const Stance* s : {&s0, &s1}) {
    for (Leg leg : kAllLegs) {
      if (s->clearance_m[idx(leg)] > o.planted_tolerance_m) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "the %s posture's four feet are not on one plane (%s is %.1f mm above "
                      "the floor of the other three)",
                      s == &s0 ? "start" : "target", std::string(leg_name(leg)).c_str(),
                      s->clearance_m[idx(leg)] * 1e3);
        t.failure = buf;
        return t;
      }
    }
  }
  t.body_start = frame_of(floor_frame(s0.floor));
  const Eigen::Isometry3d target_own = frame_of(floor_frame(s1.floor));
  std::array<Eigen::Vector3d, 4> c0, c1;
  for (Leg leg : kAllLegs) {
    c0[idx(leg)] = t.body_start * s0.contact_m[idx(leg)];
    c1[idx(leg)] = target_own * s1.contact_m[idx(leg)];
  }
  // The anchor: the front paws' mean contact does not move.
  const Eigen::Vector2d d = front_mean(c0) - front_mean(c1);
  const Eigen::Vector3d delta(d.x(), d.y(), 0.0);
  t.body_target = Eigen::Translation3d(delta) * target_own;
  for (Leg leg : kAllLegs) {
    FootTarget& f = t.feet[idx(leg)];
    f.leg = leg;
    f.from_m = c0[idx(leg)];
    f.from_m.z() = 0.0;
    f.to_m = c1[idx(leg)] + delta;
    f.to_m.z() = 0.0;
    f.distance_m = (f.to_m - f.from_m).head<2>().norm();
    f.steps = f.distance_m > o.planted_tolerance_m;
  }
  // k = 1 first (the single-step plan, steps at the target pose first: the less the body moves
  // after a foot is placed, the less that foot creeps; a planted paw whose shank turns under load
  // tends to roll, which the simulator shows as a few millimetres; docs/reach_mark.md), then the
  // long moves split into 2..max_stages stages; the smallest k that checks is used.
  std::string failures;
  const bool any_step =
      std::any_of(t.feet.begin(), t.feet.end(), [](const FootTarget& f) { return f.steps; });
  const int max_stages = any_step ? std::max(1, o.max_stages) : 1;
  for (int k = 1; k <= max_stages; ++k) {
    std::string failure;
    if (plan_in_stages(model, t, from, to, k, o, failure)) return t;
    failures += (failures.empty() ? "" : "; ") +
                (k == 1 ? std::string("the steps made at ") : std::to_string(k) + " stages: ") +
                failure;
  }
  t.phases.clear();
  t.min_margin_m = {};
  t.failure = "no planted-feet transition with " + failures;
  return t;
}

}  // namespace pawprint::skills
