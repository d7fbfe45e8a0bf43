// SPDX-License-Identifier: Apache-2.0
// The reach zone: for a posture, the floor points where each front paw can put its contact
// point — balance shift, then the whole lift → hover → lower path (reach_path.hpp) inside the
// joint limits, solved by the leg's reach instance — and that the head camera can see whole,
// with no part of the robot in front of it (body_shapes.hpp), from some head pose inside the
// head limits. One home: locate_mark's paw decision (check_paw_reach), `pawprint reach-zone`,
// and `pawprint eval`'s sampling all use it.
// Implemented in plugins/skills/support/src/reach_zone.cpp (the zone) and reach_zone_picture.cpp
// (the picture).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/leg_solver.hpp"
#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/skills/reach_path.hpp"

namespace pawprint::skills {

/// The reach instance that solves for a leg (null: the config has none for it).
using SolverLookup = std::function<const LegSolver*(Leg)>;
/// The configured reach instances of a pipeline, by leg (the first instance for each leg).
SolverLookup solvers_of(const StageAccess& stages);
/// The head poses the configured mapper maps from (FloorMapper::fixed_head_poses: a lookup
/// table's poses), empty if it maps from any pose or there is no mapper: what
/// ReachZoneOptions::head_poses must be for the zone of that pipeline.
std::vector<HeadAngles> mapper_head_poses(const StageAccess& stages);

/// Can `leg` put its contact point on `target_m` (a floor point, body frame, `joints` now)?
/// The one test behind the paw decision and the zone: the balance shift for lifting it
/// (shift_for_lift with `margin_m`; skipped when `already_shifted`), then the whole reach path
/// from where the leg is after that shift, every segment solved by `solver`. `solver_name` (the
/// reach instance's config name) only labels the reason; locate_mark passes it.
struct PawReach {
  Leg leg = Leg::LF;
  bool ok = false;
  std::string reason;       ///< why not (naming the failing part), or a summary when ok
  LiftShift balance;        ///< the shift (zero and ok when already_shifted)
  ReachPath path;           ///< the checked path (after the shift, body frame then)
  double distance_m = 0.0;  ///< from the paw's contact now to the target
};
PawReach check_paw_reach(const RobotModel& model, const LegSolver& solver,
                         const JointVector& joints, Leg leg, const Eigen::Vector3d& target_m,
                         double margin_m, const ReachPathRequest& path, bool already_shifted,
                         const std::string& solver_name = {});

/// The paw decision: which front paw reaches `target_m` (body frame, `joints` now).
struct PawDecision {
  std::optional<Leg> leg;  ///< null: unreachable
  std::string solver;      ///< the reach instance of that leg (config name)
  std::string reason;
};

/// The nearest front paw for which check_paw_reach holds: it can be lifted with a balance
/// shift of `margin_m`, and its whole reach path after that shift (plan_reach_path, the one
/// reach_paw executes: `path` gives its lift and press; start, normal and target are filled in
/// here) is solvable by the configured reach instance; otherwise the other paw; otherwise none,
/// with the reason (naming the failing path segment). `stages` supplies the reach instances
/// (e.g. left_front, right_front); a leg without one cannot be chosen. `shifted_for`: the weight is
/// already shifted for lifting this paw (re-locating after shift_weight): only it is considered,
/// with no further shift, its path checked from `joints`. locate_mark decides with it, and
/// head_sweep asks it whether a candidate is reachable.
PawDecision decide_paw(const RobotModel& model, const StageAccess& stages,
                       const JointVector& joints, const Eigen::Vector3d& target_m, double margin_m,
                       const ReachPathRequest& path = {}, const Leg* shifted_for = nullptr);

/// How far inside the image a mark seen whole must lie (x in [m, width − 1 − m]): a detection
/// touching the outermost pixel counts as cut by the image edge, and a rendered blob spreads by
/// about a pixel.
inline constexpr double kWholeViewMarginPx = 3.0;

/// The one test of "the camera sees this floor disc whole", behind the zone's visible cells and
/// locate_mark's choice of another head pose: from `head` with the legs at `joints`, 25 points of
/// the disc of `radius_m` around `centre_m` on the stance's floor (its centre, 16 on the rim, 8 at
/// half the radius) project at least `margin_px` inside the image, and no link shape of the
/// robot (body_shapes.hpp) lies on the line from the camera to any of them.
bool sees_disc_whole(const RobotModel& model, const JointVector& joints, const HeadAngles& head,
                     const Eigen::Vector3d& centre_m, double radius_m,
                     double margin_px = kWholeViewMarginPx);

/// The head poses the zone tries to see a mark at `centre_m` from: `fixed` (a mapper's poses) if
/// any, else aiming at it (look_at) at five nods over the nod limits, each from `from` and from
/// straight ahead (tilt −0.8, pan 0).
std::vector<HeadAngles> whole_view_candidates(const RobotModel& model,
                                              const Eigen::Vector3d& centre_m,
                                              const std::vector<HeadAngles>& fixed,
                                              const HeadAngles& from);

struct ReachZoneOptions {
  double cell_m = 0.0025;     ///< grid step on the floor
  double extent_m = 0.10;     ///< half-width of the square window around each front paw
  double mark_size_m = 0.04;  ///< the mark (any yaw) must be seen whole: its circumscribed disc
  double margin_m = 0.015;    ///< balance margin of the lift (locate_mark's margin_m)
  /// A cell counts as reachable only if the paw reaches every cell centre within this distance
  /// (an erosion of the reachable cells, at the grid's resolution). Why: the zone is computed
  /// from the ideal posture and the cell centre, the robot decides and reaches from its measured,
  /// servo-sagged posture and a mark located to within about 3 mm; without it, marks just inside
  /// the reach edge failed (docs/reach_mark.md, "The reach zone": the reach margin).
  double reach_margin_m = 0.0025;
  ReachPathRequest path;  ///< lift_m, press_m, ... of the checked path (start/target filled in)
  /// Head poses the behaviour may look from; empty: any pose inside the head limits.
  std::vector<HeadAngles> head_poses;
  /// The nod locate_mark looks with before it decides (the search's nod): the reach is checked
  /// with the head where locate_mark decides from (locate_head_pose), because the head's mass
  /// moves the centre of mass and so the balance shift the lift needs.
  double locate_nod_rad = -0.2;
  double image_margin_px = kWholeViewMarginPx;  ///< sees_disc_whole's margin
  /// false: test visibility only in reachable cells (the stance search: only usable counts; the
  /// visible area is then a lower bound).
  bool visibility_everywhere = true;
};

/// One front paw's zone on a grid of floor cells (floor coordinates of the posture's stance,
/// stance.hpp: origin below the body origin, e1 forward, e2 left).
enum ZoneCell : std::uint8_t { kReachable = 1, kVisible = 2, kUsable = kReachable | kVisible };
struct PawZone {
  Leg leg = Leg::LF;
  Eigen::Vector2d contact_m = Eigen::Vector2d::Zero();  ///< the paw's contact, floor coordinates
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();   ///< centre of cell (0, 0)
  double cell_m = 0.0;
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> cells;  ///< ZoneCell flags, index iy * nx + ix
  double reachable_cm2 = 0.0, visible_cm2 = 0.0, usable_cm2 = 0.0;
  /// The largest weight shift lifting this paw needs over its reachable cells (the shift
  /// depends on the head pose the cell is decided from: locate_head_pose).
  LiftShift balance;
  std::string reason;  ///< why nothing is reachable (no balance shift, no reach instance), else ""
  std::uint8_t at(const Eigen::Vector2d& floor_m) const;  ///< 0 outside the grid
  Eigen::Vector2d centre(int ix, int iy) const;
};
struct ReachZone {
  std::string posture;  ///< name in the robot description ("" if given as joints)
  JointVector joints{};
  Stance stance;
  FloorFrame floor;
  std::array<PawZone, 2> paws;  ///< LF, RF
  /// Usable by either paw.
  bool usable(const Eigen::Vector2d& floor_m) const;
};
/// Where locate_mark's head is when it decides for a mark at `target_m` (body frame): with fixed
/// `poses` (a lookup table's), the one nearest (tilt, pan) to aiming at the mark; without,
/// aiming at it (look_at from `from` at `nod_rad`: locate centres the mark in the image).
HeadAngles locate_head_pose(const RobotModel& model, const Eigen::Vector3d& target_m,
                            const std::vector<HeadAngles>& poses, const HeadAngles& from,
                            double nod_rad);

/// The joints a zone cell at `target_m` is checked with: `posture` with the head at
/// locate_head_pose (options.head_poses, options.locate_nod_rad; aims rounded to 0.01 rad, which
/// moves the centre of mass by well under 0.1 mm, so that cells share one balance shift).
JointVector zone_decision_joints(const RobotModel& model, const JointVector& posture,
                                 const Eigen::Vector3d& target_m, const ReachZoneOptions& options);

/// Throws std::invalid_argument for a posture outside the joint limits, whose four feet are not
/// on one plane (within 3 mm), or a description without link shapes (naming the missing ones).
/// Reachable cells: check_paw_reach from the posture with the head at locate_head_pose for the
/// cell (options.head_poses, locate_nod_rad), the shift computed once per head pose, and every cell
/// centre within options.reach_margin_m reachable too. Visible cells:
/// every point of the mark's disc (outline and inside) projects at least image_margin_px inside the
/// image and no robot shape (posture, pre-shift: where locate looks from) is on its line to the
/// camera, from one of options.head_poses, or (empty) from look_at the cell at five nod values
/// across the nod limits (tilt and pan clamped to theirs).
ReachZone compute_reach_zone(const RobotModel& model, const JointVector& posture,
                             const SolverLookup& solvers, const ReachZoneOptions& options);

/// Head tilt and pan (nod fixed at `nod_rad`) that put `target_m` (body frame) on the camera's
/// optical axis, within the head's joint limits (the closest the limits allow). Gauss–Newton on
/// the head-chain kinematics, starting from `start`. (locate_mark's look_at.)
HeadAngles look_at(const RobotModel& model, const Eigen::Vector3d& target_m,
                   const HeadAngles& start, double nod_rad);

/// The floor point (body frame) at floor coordinates `floor_m` of `floor`.
inline Eigen::Vector3d floor_point(const FloorFrame& floor, const Eigen::Vector2d& floor_m) {
  return floor.origin + floor.direction(floor_m);
}

}  // namespace pawprint::skills

// The picture (implemented in plugins/skills/support/src/reach_zone_picture.cpp with OpenCV via
// pawprint_vision): a top view of the floor, x up the image, y to the left.
#include "pawprint/core/image.hpp"
namespace pawprint::skills {
/// A point drawn on the zone picture (e.g. an eval mark coloured by its outcome).
struct ZoneMarker {
  Eigen::Vector2d floor_m = Eigen::Vector2d::Zero();  ///< floor coordinates of the zone
  std::array<std::uint8_t, 3> rgb{255, 255, 255};
};
/// A named outline drawn on the picture (e.g. the eval's sampling region), floor coordinates.
struct ZoneOutline {
  std::string label;
  std::vector<Eigen::Vector2d> polygon_m;
  std::array<std::uint8_t, 3> rgb{255, 255, 255};
};
/// Top view: the four feet, each paw's reachable, visible and usable cells, the outlines and
/// markers, a legend with the areas. rgb8.
Image draw_reach_zone(const ReachZone& zone, const std::vector<ZoneOutline>& outlines = {},
                      const std::vector<ZoneMarker>& markers = {}, double px_per_m = 2500.0);
}  // namespace pawprint::skills
