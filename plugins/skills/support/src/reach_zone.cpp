// SPDX-License-Identifier: Apache-2.0
#include "pawprint/skills/reach_zone.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>

#include <Eigen/LU>

#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint::skills {

namespace {

std::string mm_text(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", m * 1e3);
  return buf;
}

/// What the cells of one paw share: the weight shift and where the path starts after it.
struct ShiftedStart {
  bool ok = false;          ///< the balance shift exists
  std::string reason;       ///< when not ok
  std::string follow_fail;  ///< the reach instance cannot follow the shift: why
  LiftShift balance;
  LegAngles start_rad = LegAngles::Zero();
  Eigen::Vector3d floor_normal = Eigen::Vector3d::UnitZ();
};

std::string instance_label(const std::string& solver_name) {
  return solver_name.empty() ? std::string("the reach instance")
                             : "reach instance '" + solver_name + "'";
}

/// The balance shift for lifting `leg` from `joints`, then the reach instance following it
/// (shift_weight moves every foot, the lifted one too, by −shift in the body frame).
ShiftedStart shifted_start(const RobotModel& model, const LegSolver& solver,
                           const JointVector& joints, Leg leg, double margin_m,
                           const std::string& solver_name) {
  ShiftedStart s;
  const std::string name(leg_name(leg));
  s.balance = shift_for_lift(model, joints, leg, margin_m);
  if (!s.balance.ok()) {
    s.reason = name + " cannot be lifted safely: " + s.balance.reason;
    return s;
  }
  const Eigen::Vector3d ball_now =
      model.foot_point(leg, leg_angles(joints, leg), FootPoint::ball_centre);
  const IkResult start =
      solver.solve(ball_now - s.balance.shift_m, FootPoint::ball_centre, leg_angles(joints, leg));
  s.ok = true;
  if (!start.ok()) {
    s.follow_fail = name + ": " + instance_label(solver_name) +
                    " cannot follow the balance shift (" +
                    std::string(ik_status_name(start.status)) + ")";
    return s;
  }
  JointVector after = s.balance.joints_after;
  set_leg_angles(after, leg, start.angles_rad);
  s.start_rad = start.angles_rad;
  s.floor_normal = standing_floor_normal(model, after, leg);
  return s;
}

/// The per-target part of check_paw_reach once the shift is known: the exact IK of the ball over
/// the target after the shift (kinematics' choose_reaching_paw), then the whole path.
void check_target(const RobotModel& model, const LegSolver& solver, const JointVector& joints,
                  const ShiftedStart& s, const Eigen::Vector3d& target_m,
                  const ReachPathRequest& path, const std::string& solver_name, PawReach& out) {
  const std::string name(leg_name(out.leg));
  const Eigen::Vector3d ball_target =
      target_m + model.ball_radius_m() * s.balance.stance.floor.normal - s.balance.shift_m;
  const IkResult reach =
      model.solve_leg(out.leg, ball_target, FootPoint::ball_centre, leg_angles(joints, out.leg));
  if (!reach.ok()) {
    out.reason = name + " cannot reach the target after a " + mm_text(s.balance.shift_m.norm()) +
                 " balance shift (" + std::string(ik_status_name(reach.status)) + ", misses by " +
                 mm_text(reach.residual_m) + ")";
    return;
  }
  if (!s.follow_fail.empty()) {
    out.reason = s.follow_fail;
    return;
  }
  ReachPathRequest r = path;
  r.start_rad = s.start_rad;
  r.floor_normal = s.floor_normal;
  r.target_m = target_m - s.balance.shift_m;
  r.ball_radius_m = model.ball_radius_m();
  out.path = plan_reach_path(solver, r);
  if (!out.path.ok()) {
    out.reason = name + ": " + instance_label(solver_name) + ": " + out.path.failure;
    return;
  }
  out.ok = true;
  out.reason = name + " reaches after a " + mm_text(s.balance.shift_m.norm()) +
               " balance shift; the target is " + mm_text(out.distance_m) +
               " from the paw (whole path checked)";
}

}  // namespace

std::vector<HeadAngles> mapper_head_poses(const StageAccess& stages) {
  const FloorMapper* mapper = stages.mapper();
  return mapper != nullptr ? mapper->fixed_head_poses() : std::vector<HeadAngles>{};
}

SolverLookup solvers_of(const StageAccess& stages) {
  std::array<const LegSolver*, 4> by_leg{};
  for (const std::string& n : stages.leg_solver_names()) {
    const LegSolver* s = stages.leg_solver(n);
    if (s == nullptr) continue;
    const std::size_t i = static_cast<std::size_t>(s->leg());
    if (by_leg[i] == nullptr) by_leg[i] = s;
  }
  return [by_leg](Leg leg) { return by_leg[static_cast<std::size_t>(leg)]; };
}

PawReach check_paw_reach(const RobotModel& model, const LegSolver& solver,
                         const JointVector& joints, Leg leg, const Eigen::Vector3d& target_m,
                         double margin_m, const ReachPathRequest& path, bool already_shifted,
                         const std::string& solver_name) {
  PawReach out;
  out.leg = leg;
  const std::string name(leg_name(leg));
  if (already_shifted) {
    // The weight is already on the other three feet: no new shift, the path from here.
    out.distance_m =
        (model.foot_point(leg, leg_angles(joints, leg), FootPoint::contact) - target_m).norm();
    ReachPathRequest r = path;
    r.start_rad = leg_angles(joints, leg);
    r.floor_normal = standing_floor_normal(model, joints, leg);
    r.target_m = target_m;
    r.ball_radius_m = model.ball_radius_m();
    out.path = plan_reach_path(solver, r);
    if (!out.path.ok()) {
      out.reason = name + " (weight already shifted): " + instance_label(solver_name) + ": " +
                   out.path.failure;
      return out;
    }
    out.ok = true;
    out.reason = name + " (weight already shifted): whole path checked";
    return out;
  }
  const Stance now = compute_stance(model, joints);
  out.distance_m = (now.contact_m[static_cast<std::size_t>(leg)] - target_m).norm();
  const ShiftedStart s = shifted_start(model, solver, joints, leg, margin_m, solver_name);
  out.balance = s.balance;
  if (!s.ok) {
    out.reason = s.reason;
    return out;
  }
  check_target(model, solver, joints, s, target_m, path, solver_name, out);
  return out;
}

HeadAngles locate_head_pose(const RobotModel& model, const Eigen::Vector3d& target_m,
                            const std::vector<HeadAngles>& poses, const HeadAngles& from,
                            double nod_rad) {
  const HeadAngles aim = look_at(model, target_m, from, nod_rad);
  if (poses.empty()) return aim;
  const HeadAngles* best = &poses.front();
  for (const HeadAngles& h : poses) {
    if (std::hypot(h.tilt_rad - aim.tilt_rad, h.pan_rad - aim.pan_rad) <
        std::hypot(best->tilt_rad - aim.tilt_rad, best->pan_rad - aim.pan_rad))
      best = &h;
  }
  return *best;
}

JointVector zone_decision_joints(const RobotModel& model, const JointVector& posture,
                                 const Eigen::Vector3d& target_m, const ReachZoneOptions& options) {
  const double nod = options.locate_nod_rad;
  HeadAngles h =
      locate_head_pose(model, target_m, options.head_poses, HeadAngles{-1.0, 0.0, nod}, nod);
  if (options.head_poses.empty()) {
    const auto round = [](double a) { return std::round(a * 100.0) / 100.0; };
    h = HeadAngles{round(h.tilt_rad), round(h.pan_rad), round(h.nod_rad)};
  }
  JointVector joints = posture;
  set_head_angles(joints, h);
  return joints;
}

HeadAngles look_at(const RobotModel& model, const Eigen::Vector3d& target_m,
                   const HeadAngles& start, double nod_rad) {
  const JointLimits& tilt_limits = model.limits(JointId::head_tilt);
  const JointLimits& pan_limits = model.limits(JointId::head_pan);
  // Normalised image coordinates of the target (x right, y down over the optical axis).
  const auto error = [&](double tilt, double pan) {
    const CameraPose c = model.camera_pose(HeadAngles{tilt, pan, nod_rad});
    const Eigen::Vector3d q = c.axes.transpose() * (target_m - c.position_m);
    const double z = std::max(q.z(), 1e-3);  // behind the camera: push it forward
    return Eigen::Vector2d(q.x() / z, q.y() / z);
  };
  double tilt = tilt_limits.clamp(start.tilt_rad);
  double pan = pan_limits.clamp(start.pan_rad);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d e = error(tilt, pan);
    if (e.norm() < 1e-6) break;
    const double h = 1e-5;
    Eigen::Matrix2d j;
    j.col(0) = (error(tilt + h, pan) - e) / h;
    j.col(1) = (error(tilt, pan + h) - e) / h;
    if (std::fabs(j.determinant()) < 1e-12) break;
    const Eigen::Vector2d step = j.inverse() * e;
    tilt = tilt_limits.clamp(tilt - std::clamp(step.x(), -0.3, 0.3));
    pan = pan_limits.clamp(pan - std::clamp(step.y(), -0.3, 0.3));
  }
  return {tilt, pan, nod_rad};
}

std::uint8_t PawZone::at(const Eigen::Vector2d& floor_m) const {
  if (cell_m <= 0.0) return 0;
  const Eigen::Vector2d g = (floor_m - origin_m) / cell_m;
  const long ix = std::lround(g.x());
  const long iy = std::lround(g.y());
  if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) return 0;
  return cells[static_cast<std::size_t>(iy * nx + ix)];
}

Eigen::Vector2d PawZone::centre(int ix, int iy) const {
  return origin_m + cell_m * Eigen::Vector2d(ix, iy);
}

bool ReachZone::usable(const Eigen::Vector2d& floor_m) const {
  return std::any_of(paws.begin(), paws.end(),
                     [&](const PawZone& p) { return (p.at(floor_m) & kUsable) == kUsable; });
}

namespace {

void check_posture(const RobotModel& model, const JointVector& posture, const Stance& stance) {
  std::string bad;
  for (std::size_t j = 0; j < static_cast<std::size_t>(JointId::tail_tilt); ++j) {
    const JointId id = static_cast<JointId>(j);
    const JointLimits& l = model.limits(id);
    if (!l.contains(posture[j], 1e-9)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s%s = %.4f rad outside [%.4f, %.4f]",
                    bad.empty() ? "" : ", ", std::string(joint_name(id)).c_str(), posture[j],
                    l.min_rad, l.max_rad);
      bad += buf;
    }
  }
  if (!bad.empty()) {
    throw std::invalid_argument("reach zone: the posture is outside the joint limits: " + bad);
  }
  for (const Leg leg : kAllLegs) {
    const double c = stance.clearance_m[static_cast<std::size_t>(leg)];
    if (c > 0.003) {
      throw std::invalid_argument(
          "reach zone: the posture's feet are not on one plane: " + std::string(leg_name(leg)) +
          " is " + mm_text(c) + " above the plane of the other three (at most 3 mm)");
    }
  }
  const std::vector<std::string> missing = missing_link_shapes(model.description());
  if (!missing.empty()) {
    std::string names;
    for (const std::string& n : missing) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument(
        "reach zone: the robot description has no link shapes (shapes:) for " + names +
        ": visibility needs the robot's own body");
  }
}

/// The mark's disc on the floor: centre, a ring on its outline and one halfway in, as offsets
/// in floor coordinates.
std::vector<Eigen::Vector2d> disc_offsets(double radius_m) {
  std::vector<Eigen::Vector2d> out{Eigen::Vector2d::Zero()};
  const double kPi = 3.14159265358979323846;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * kPi * k / 16.0;
    out.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a));
  }
  for (int k = 0; k < 8; ++k) {
    const double a = 2.0 * kPi * (k + 0.5) / 8.0;
    out.emplace_back(0.5 * radius_m * std::cos(a), 0.5 * radius_m * std::sin(a));
  }
  return out;
}

/// The camera sees every point at least `margin_px` inside the image (x in [m, width − 1 − m])
/// and no shape is on the line from it to any of them.
bool sees_points(const CameraPose& camera, const std::vector<PosedShape>& shapes,
                 const PinholeIntrinsics& k, const std::vector<Eigen::Vector3d>& points,
                 double margin_px) {
  const double w = k.width_px, h = k.height_px;
  for (const Eigen::Vector3d& x : points) {
    const Eigen::Vector3d q = camera.axes.transpose() * (x - camera.position_m);
    const std::optional<Eigen::Vector2d> px = project(k, q);
    if (!px || px->x() < margin_px || px->y() < margin_px || px->x() > w - 1.0 - margin_px ||
        px->y() > h - 1.0 - margin_px) {
      return false;
    }
  }
  for (const Eigen::Vector3d& x : points) {
    if (segment_blocked(shapes, camera.position_m, x)) return false;
  }
  return true;
}

PinholeIntrinsics image_intrinsics(const RobotModel& model) {
  PinholeIntrinsics k = model.camera().intrinsics();
  if (k.width_px <= 0) {
    k.width_px = model.camera().width_px;
    k.height_px = model.camera().height_px;
  }
  return k;
}

/// Decides visibility of one mark position from head poses.
class Visibility {
 public:
  Visibility(const RobotModel& model, const JointVector& posture, const FloorFrame& floor,
             const ReachZoneOptions& o)
      : model_(model),
        posture_(posture),
        floor_(floor),
        k_(image_intrinsics(model)),
        margin_px_(o.image_margin_px),
        offsets_(disc_offsets(0.5 * std::sqrt(2.0) * o.mark_size_m)) {
    if (!o.head_poses.empty()) {
      for (const HeadAngles& h : o.head_poses) fixed_.push_back(posed(h));
    } else {
      const JointLimits& nod = model.limits(JointId::head_nod);
      for (int i = 0; i < 5; ++i) {
        nods_.push_back(nod.min_rad + (nod.max_rad - nod.min_rad) * i / 4.0);
        seeds_.push_back(HeadAngles{-0.8, 0.0, nods_.back()});
      }
    }
  }

  bool visible(const Eigen::Vector2d& centre_m) {
    points_.clear();
    for (const Eigen::Vector2d& d : offsets_) points_.push_back(floor_point(floor_, centre_m + d));
    if (!fixed_.empty()) {
      for (const Posed& p : fixed_) {
        if (sees(p)) return true;
      }
      return false;
    }
    const Eigen::Vector3d target = points_.front();
    // The nod that worked last first: neighbouring cells are mostly seen from the same one.
    for (std::size_t t = 0; t < nods_.size(); ++t) {
      const std::size_t i = (last_ + t) % nods_.size();
      seeds_[i] = look_at(model_, target, seeds_[i], nods_[i]);
      if (sees(posed(seeds_[i]))) {
        last_ = i;
        return true;
      }
      // The warm start can end at a limit far from the answer: once more from straight ahead.
      const HeadAngles cold = look_at(model_, target, HeadAngles{-0.8, 0.0, nods_[i]}, nods_[i]);
      if (sees(posed(cold))) {
        seeds_[i] = cold;
        last_ = i;
        return true;
      }
    }
    return false;
  }

 private:
  struct Posed {
    CameraPose camera;
    std::vector<PosedShape> shapes;
  };
  Posed posed(const HeadAngles& h) const {
    return Posed{model_.camera_pose(h), pose_shapes(model_, posture_, h)};
  }
  bool sees(const Posed& p) const {
    return sees_points(p.camera, p.shapes, k_, points_, margin_px_);
  }

  const RobotModel& model_;
  const JointVector& posture_;
  const FloorFrame& floor_;
  PinholeIntrinsics k_;
  double margin_px_;
  std::vector<Eigen::Vector2d> offsets_;
  std::vector<Posed> fixed_;
  std::vector<double> nods_;
  std::vector<HeadAngles> seeds_;
  std::size_t last_ = 0;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace

bool sees_disc_whole(const RobotModel& model, const JointVector& joints, const HeadAngles& head,
                     const Eigen::Vector3d& centre_m, double radius_m, double margin_px) {
  const FloorFrame floor = floor_frame(compute_stance(model, joints).floor);
  const Eigen::Vector2d c = floor.to_2d(centre_m);
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector2d& d : disc_offsets(radius_m))
    points.push_back(floor_point(floor, c + d));
  return sees_points(model.camera_pose(head), pose_shapes(model, joints, head),
                     image_intrinsics(model), points, margin_px);
}

std::vector<HeadAngles> whole_view_candidates(const RobotModel& model,
                                              const Eigen::Vector3d& centre_m,
                                              const std::vector<HeadAngles>& fixed,
                                              const HeadAngles& from) {
  if (!fixed.empty()) return fixed;
  std::vector<HeadAngles> out;
  const JointLimits& nod = model.limits(JointId::head_nod);
  for (int i = 0; i < 5; ++i) {
    const double n = nod.min_rad + (nod.max_rad - nod.min_rad) * i / 4.0;
    out.push_back(look_at(model, centre_m, from, n));
    out.push_back(look_at(model, centre_m, HeadAngles{-0.8, 0.0, n}, n));
  }
  return out;
}

ReachZone compute_reach_zone(const RobotModel& model, const JointVector& posture,
                             const SolverLookup& solvers, const ReachZoneOptions& options) {
  if (!(options.cell_m > 0.0) || !(options.extent_m > 0.0)) {
    throw std::invalid_argument("reach zone: cell_m and extent_m must be > 0");
  }
  if (!(options.reach_margin_m >= 0.0) || !(options.reach_margin_m <= options.extent_m)) {
    throw std::invalid_argument("reach zone: reach_margin_m must be in [0, extent_m]");
  }
  ReachZone zone;
  zone.joints = posture;
  zone.stance = compute_stance(model, posture);
  check_posture(model, posture, zone.stance);
  zone.floor = floor_frame(zone.stance.floor);
  const int half = static_cast<int>(std::lround(options.extent_m / options.cell_m));
  const double cell_cm2 = options.cell_m * options.cell_m * 1e4;
  Visibility visibility(model, posture, zone.floor, options);
  const Leg front[2] = {Leg::LF, Leg::RF};
  for (int k = 0; k < 2; ++k) {
    PawZone& z = zone.paws[static_cast<std::size_t>(k)];
    z.leg = front[k];
    const std::size_t li = static_cast<std::size_t>(z.leg);
    z.contact_m = zone.floor.to_2d(zone.stance.contact_m[li]);
    z.cell_m = options.cell_m;
    z.nx = z.ny = 2 * half + 1;
    z.origin_m = z.contact_m - Eigen::Vector2d::Constant(half * options.cell_m);
    z.cells.assign(static_cast<std::size_t>(z.nx) * static_cast<std::size_t>(z.ny), 0);
    const LegSolver* solver = solvers ? solvers(z.leg) : nullptr;
    // The shifted start per head pose decided from (aims rounded to 0.01 rad: the centre of mass
    // moves by well under 0.1 mm between them).
    std::map<std::array<long, 3>, ShiftedStart> shifts;  // per head pose decided from
    if (solver == nullptr) {
      z.reason =
          std::string(leg_name(z.leg)) + ": no reach instance for " + std::string(leg_name(z.leg));
    }
    std::string failure;  // why a cell's shift failed (the reason if no cell is reachable)
    // Pass 1: can the paw reach each cell's centre (from the ideal posture)?
    // Per cell: its shift (an entry of `shifts`, whose nodes stay put) if the paw reaches it.
    std::vector<const LiftShift*> reached(z.cells.size(), nullptr);
    for (int iy = 0; iy < z.ny && solver != nullptr; ++iy) {
      for (int ix = 0; ix < z.nx; ++ix) {
        const std::size_t i = static_cast<std::size_t>(iy * z.nx + ix);
        const Eigen::Vector3d target = floor_point(zone.floor, z.centre(ix, iy));
        const JointVector joints = zone_decision_joints(model, posture, target, options);
        const HeadAngles h = head_angles(joints);
        const std::array<long, 3> key{std::lround(h.tilt_rad * 1e4), std::lround(h.pan_rad * 1e4),
                                      std::lround(h.nod_rad * 1e4)};
        auto it = shifts.find(key);
        if (it == shifts.end())
          it = shifts
                   .emplace(key, shifted_start(model, *solver, joints, z.leg, options.margin_m, {}))
                   .first;
        const ShiftedStart& s = it->second;
        if (!s.ok || !s.follow_fail.empty()) {
          if (failure.empty()) failure = s.ok ? s.follow_fail : s.reason;
          continue;
        }
        PawReach r;
        r.leg = z.leg;
        r.distance_m = (zone.stance.contact_m[li] - target).norm();
        check_target(model, *solver, joints, s, target, options.path, {}, r);
        if (r.ok) reached[i] = &s.balance;
      }
    }
    // Pass 2: a cell is reachable only if every cell centre within reach_margin_m is (cells
    // beyond the grid count as not reachable), then the visibility.
    const int m = static_cast<int>(std::floor(options.reach_margin_m / options.cell_m + 1e-9));
    const auto reachable_with_margin = [&](int ix, int iy) {
      for (int dy = -m; dy <= m; ++dy) {
        for (int dx = -m; dx <= m; ++dx) {
          if (std::hypot(dx, dy) * options.cell_m > options.reach_margin_m + 1e-9) continue;
          const int x = ix + dx, y = iy + dy;
          if (x < 0 || y < 0 || x >= z.nx || y >= z.ny) return false;
          if (reached[static_cast<std::size_t>(y * z.nx + x)] == nullptr) return false;
        }
      }
      return true;
    };
    for (int iy = 0; iy < z.ny; ++iy) {
      for (int ix = 0; ix < z.nx; ++ix) {
        const std::size_t i = static_cast<std::size_t>(iy * z.nx + ix);
        std::uint8_t flags = 0;
        if (reached[i] != nullptr && reachable_with_margin(ix, iy)) {
          flags |= kReachable;
          if (reached[i]->shift_m.norm() >= z.balance.shift_m.norm()) z.balance = *reached[i];
        }
        if ((options.visibility_everywhere || (flags & kReachable) != 0) &&
            visibility.visible(z.centre(ix, iy))) {
          flags |= kVisible;
        }
        z.cells[i] = flags;
        if (flags & kReachable) z.reachable_cm2 += cell_cm2;
        if (flags & kVisible) z.visible_cm2 += cell_cm2;
        if ((flags & kUsable) == kUsable) z.usable_cm2 += cell_cm2;
      }
    }
    if (z.reason.empty() && z.reachable_cm2 == 0.0) z.reason = failure;
  }
  return zone;
}

PawDecision decide_paw(const RobotModel& model, const StageAccess& stages,
                       const JointVector& joints, const Eigen::Vector3d& target_m, double margin_m,
                       const ReachPathRequest& path, const Leg* shifted_for) {
  PawDecision out;
  const auto find_solver = [&](Leg leg, std::string& name) -> const LegSolver* {
    for (const std::string& n : stages.leg_solver_names()) {
      const LegSolver* s = stages.leg_solver(n);
      if (s != nullptr && s->leg() == leg) {
        name = n;
        return s;
      }
    }
    return nullptr;
  };
  if (shifted_for != nullptr) {
    // Re-locating after the weight shift for this paw: no new shift, the path from here.
    const Leg leg = *shifted_for;
    const std::string name(leg_name(leg));
    std::string solver_name;
    const LegSolver* solver = find_solver(leg, solver_name);
    if (solver == nullptr) {
      out.reason = name + ": the config has no reach instance for " + name;
      return out;
    }
    const PawReach r =
        check_paw_reach(model, *solver, joints, leg, target_m, margin_m, path, true, solver_name);
    out.reason = r.reason;
    if (!r.ok) return out;
    out.leg = leg;
    out.solver = solver_name;
    return out;
  }
  // Candidates nearer first (contact now to the target); each must pass check_paw_reach with its
  // reach instance: the balance shift, the exact IK after it, the whole reach path.
  const Stance now = compute_stance(model, joints);
  std::array<Leg, 2> order{Leg::LF, Leg::RF};
  const auto distance = [&](Leg leg) {
    return (now.contact_m[static_cast<std::size_t>(leg)] - target_m).norm();
  };
  if (distance(Leg::RF) < distance(Leg::LF)) std::swap(order[0], order[1]);
  std::string why_not;
  for (const Leg leg : order) {
    const std::string name(leg_name(leg));
    const auto reject = [&](const std::string& why) {
      why_not += (why_not.empty() ? "" : "; ") + why;
    };
    std::string solver_name;
    const LegSolver* solver = find_solver(leg, solver_name);
    if (solver == nullptr) {
      reject(name + ": the config has no reach instance for " + name +
             " (add one under pipeline.reach)");
      continue;
    }
    const PawReach r =
        check_paw_reach(model, *solver, joints, leg, target_m, margin_m, path, false, solver_name);
    if (!r.ok) {
      reject(r.reason);
      continue;
    }
    out.leg = leg;
    out.solver = solver_name;
    out.reason = r.reason;
    if (!why_not.empty()) out.reason += "; not the nearer paw: " + why_not;
    return out;
  }
  out.reason = "neither front paw: " + why_not;
  return out;
}

}  // namespace pawprint::skills
