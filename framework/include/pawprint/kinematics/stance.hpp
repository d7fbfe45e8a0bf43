// SPDX-License-Identifier: Apache-2.0
// Stance and balance from the leg kinematics: where the floor is in the body frame, the whole-body
// centre of mass over the support polygon, the body shift that makes lifting a paw safe, the
// choice of the paw that reaches a floor target, and the view geometry the mappers use.
//
// Gravity is along −(floor normal). "Floor coordinates" are 2-D coordinates in the floor plane:
// origin below the body origin, e1 = body x projected onto the floor, e2 = normal × e1 (left).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/leg_solver.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {

struct Stance {
  FloorPlane floor;            ///< body frame, normal up
  double body_height_m = 0.0;  ///< height of the body origin above the floor
  double roll_rad = 0.0;       ///< body attitude over the floor: about +x (right side down)
  double pitch_rad =
      0.0;  ///< about +y (nose down); floor normal = (−sin p, sin r cos p, cos r cos p)
  std::array<Eigen::Vector3d, 4> ball_centre_m;  ///< indexed by Leg
  std::array<Eigen::Vector3d, 4> contact_m;      ///< ball centre − radius · floor normal
  std::array<double, 4> clearance_m{};  ///< ball bottom above the floor; 0 for the feet on it
  std::array<bool, 4> support{};        ///< feet that carry the robot
};

/// The stance of the current joint angles with all four feet down: the floor is tangent to the
/// balls of the supporting feet. If the four balls are not coplanar the robot rests on the
/// three whose triangle holds the centre of mass best (the fourth then has clearance > 0).
Stance compute_stance(const RobotModel& model, const JointVector& joints);
/// The same with a given set of feet on the floor (at least three; with four, least squares).
/// Throws std::invalid_argument with fewer than three.
Stance compute_stance(const RobotModel& model, const JointVector& joints,
                      const std::array<bool, 4>& on_floor);

struct FloorFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< body origin projected onto the floor
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Projection along the normal (a point's "shadow" under gravity).
  Eigen::Vector2d to_2d(const Eigen::Vector3d& p) const;
  /// A floor-plane displacement as a body-frame vector.
  Eigen::Vector3d direction(const Eigen::Vector2d& d) const { return d.x() * e1 + d.y() * e2; }
};
FloorFrame floor_frame(const FloorPlane& floor);

/// Convex hull, counter-clockwise, of floor points (duplicates and collinear points removed).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);
/// Signed distance of `p` to a convex counter-clockwise polygon: > 0 inside (distance to the
/// nearest edge), < 0 outside (minus the distance to the polygon).
double polygon_margin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// The centre of mass over the support polygon of a stance.
struct Balance {
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();        ///< body frame
  Eigen::Vector2d com_floor_m = Eigen::Vector2d::Zero();  ///< projected, floor coordinates
  std::vector<Eigen::Vector2d> support_polygon_m;         ///< floor coordinates
  double margin_m = 0.0;                                  ///< polygon_margin of the COM
};
/// With all four feet down (compute_stance) or with `lifted` off the floor.
Balance compute_balance(const RobotModel& model, const JointVector& joints,
                        std::optional<Leg> lifted = std::nullopt);

enum class ShiftStatus {
  ok,                ///< shift found (possibly zero)
  margin_too_large,  ///< the support triangle has no point that far inside
  joint_limit,       ///< no shift the three legs can make inside their limits
};
std::string_view shift_status_name(ShiftStatus status);

/// The body shift that lets one paw leave the floor.
struct LiftShift {
  ShiftStatus status = ShiftStatus::ok;
  std::string reason;
  Leg lifted = Leg::LF;
  double margin_required_m = 0.0;
  Stance stance;  ///< the three-foot stance before the shift
  Eigen::Vector3d com_before_m = Eigen::Vector3d::Zero();  ///< body frame
  Eigen::Vector3d com_after_m = Eigen::Vector3d::Zero();   ///< body frame, after the shift
  /// COM margin in the triangle of the three other feet, before and after the shift.
  double margin_before_m = 0.0;
  double margin_after_m = 0.0;
  /// Body displacement relative to the floor, in body axes: parallel to the floor, plus
  /// −lowered_m along the floor normal. The three standing feet move by −shift in the body frame.
  /// The lifted leg keeps its angles, so it moves with the body: raise it before lowering.
  Eigen::Vector3d shift_m = Eigen::Vector3d::Zero();
  double lowered_m = 0.0;      ///< how far the body had to come down for the feet to follow
  JointVector joints_after{};  ///< three legs re-solved; everything else as given
  std::array<Eigen::Vector3d, 4> ball_centre_after_m;  ///< body frame, after the shift
  std::array<Eigen::Vector3d, 4> contact_after_m;
  bool ok() const { return status == ShiftStatus::ok; }
};
/// Finds the smallest body shift (parallel to the floor, made by moving the three other feet in
/// the body frame with the exact IK) after which the centre of mass lies inside the triangle of
/// the other three contacts by at least `margin_m`. If the standing legs are too straight to
/// slide their feet that far, the body is also lowered in 5 mm steps, up to `max_lower_m`.
/// The lifted leg keeps its angles in `joints`; the leg masses that move with the feet are
/// accounted for by iterating to a fixed point.
LiftShift shift_for_lift(const RobotModel& model, const JointVector& joints, Leg lift,
                         double margin_m = 0.015, double max_lower_m = 0.04);

/// One front paw as a candidate to reach a floor target.
struct PawOption {
  Leg leg = Leg::LF;
  bool usable = false;      ///< a balance shift exists and the paw reaches after it
  double distance_m = 0.0;  ///< from the paw's contact point now to the target
  LiftShift balance;        ///< the shift that lifting this paw needs
  IkResult reach;           ///< ball centre over the target, after that shift
  std::string reason;
};
struct PawChoice {
  std::optional<Leg> chosen;
  std::array<PawOption, 2> options;  ///< LF, RF
  std::string reason;                ///< why the chosen one, and why not the other
};
/// Which front paw should put its contact point on `target_m` (a floor point, body frame): one
/// that can lift with a balance shift of `margin_m` and reach after it; of two, the closer.
PawChoice choose_reaching_paw(const RobotModel& model, const JointVector& joints,
                              const Eigen::Vector3d& target_m, double margin_m = 0.015);

/// Head-chain camera pose plus the floor of the current stance (the mappers' input).
ViewGeometry view_geometry(const RobotModel& model, const JointVector& joints,
                           const HeadAngles& head);

/// The ray (unit, camera frame: x right, y down, z optical) through pixel (u, v).
Eigen::Vector3d pixel_ray(const PinholeIntrinsics& k, const Eigen::Vector2d& pixel);
/// The pixel a camera-frame point projects to; nullopt if it is not in front of the camera.
std::optional<Eigen::Vector2d> project(const PinholeIntrinsics& k, const Eigen::Vector3d& p_cam);
/// Where the ray from the camera of `view` along `ray` (body frame, any length) meets its floor;
/// nullopt if the ray does not go down (at or above the horizon). Inline: the calibration mapper
/// calls it per pixel.
inline std::optional<Eigen::Vector3d> ray_floor_point(const ViewGeometry& view,
                                                      const Eigen::Vector3d& ray) {
  const Eigen::Vector3d& n = view.floor.normal;
  const double along = n.dot(ray);
  if (!(along < 0.0)) return std::nullopt;
  return view.camera.position_m +
         ((view.floor.offset_m - n.dot(view.camera.position_m)) / along) * ray;
}

}  // namespace pawprint
