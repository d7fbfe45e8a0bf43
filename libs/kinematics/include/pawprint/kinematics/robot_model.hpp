// SPDX-License-Identifier: Apache-2.0
// The robot description (configs/robots/*.yaml) in SI units, and the model built from it:
// forward kinematics of the legs and the head chain, the exact leg IK, joint limits and masses.
//
// Every geometric quantity is given at the zero pose (all joint angles 0) in the body frame of
// docs/background.md §1 (origin at the centre of the J1 anchors, x forward, y left, z up). A joint
// is a revolute axis through a point; at joint angles q the chain is the product of exponentials
//   x(q) = T1(q1) T2(q2) T3(q3) x0,   Ti(q) x = point_i + Rot(axis_i, q) (x − point_i),
// so the code is driven by the description and holds no ERS-7 number of its own.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/diagnostics.hpp"
#include "pawprint/core/geometry.hpp"
#include "pawprint/core/leg_solver.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/link_shape.hpp"

namespace pawprint {

struct JointLimits {
  double min_rad = 0.0;
  double max_rad = 0.0;
  bool contains(double q_rad, double tolerance_rad = 0.0) const {
    return q_rad >= min_rad - tolerance_rad && q_rad <= max_rad + tolerance_rad;
  }
  /// Clamps into the limits; a NaN becomes the value closest to 0 inside the limits.
  double clamp(double q_rad) const {
    if (q_rad != q_rad) q_rad = 0.0;  // NaN
    return q_rad < min_rad ? min_rad : (q_rad > max_rad ? max_rad : q_rad);
  }
};

/// A point mass that moves with a link. `com_m` is its position at the zero pose (body frame).
struct PointMass {
  std::string name;
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
};

/// A revolute joint and the link it moves.
struct JointSpec {
  JointId id = JointId::count;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< a point on the axis, zero pose
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();    ///< unit direction, zero pose; + = right hand
  JointLimits limits;
  double max_speed_rad_s = 0.0;
  std::vector<PointMass> masses;  ///< masses carried by this joint's link (not by later links)
};

struct LegSpec {
  Leg leg = Leg::LF;
  std::array<JointSpec, 3> joints;                          ///< j1 rotator, j2 elevator, j3 knee
  Eigen::Vector3d ball_centre_m = Eigen::Vector3d::Zero();  ///< zero pose
};

struct HeadSpec {
  std::array<JointSpec, 3> joints;                              ///< tilt, pan, nod
  Eigen::Vector3d camera_position_m = Eigen::Vector3d::Zero();  ///< zero pose
  /// Columns image-right, image-down, optical axis at the zero pose (orthonormal, right-handed).
  Eigen::Matrix3d camera_axes = Eigen::Matrix3d::Identity();
};

struct CameraSpec {
  int width_px = 0;
  int height_px = 0;
  double horizontal_fov_rad = 0.0;
  double vertical_fov_rad = 0.0;
  /// From the fields of view: fx = (W/2)/tan(hfov/2), fy = (H/2)/tan(vfov/2), centre (W/2, H/2).
  PinholeIntrinsics from_fov;
  /// A measured calibration, if the description has one.
  std::optional<PinholeIntrinsics> calibrated;
  bool use_calibrated = false;  ///< which of the two intrinsics() returns
  const PinholeIntrinsics& intrinsics() const {
    return use_calibrated && calibrated ? *calibrated : from_fov;
  }
};

/// A joint outside the legs and the head (tail, mouth): limits and speed only.
struct OtherJointSpec {
  JointLimits limits;
  double max_speed_rad_s = 0.0;
};

/// The whole description in SI units, as read from YAML (or built in code).
struct RobotDescription {
  std::string name;
  std::filesystem::path source;  ///< the file it came from (empty when built in code)
  double ball_radius_m = 0.0;
  std::array<LegSpec, 4> legs;  ///< indexed by Leg
  HeadSpec head;
  CameraSpec camera;
  std::vector<PointMass> body_masses;  ///< fixed to the body
  std::map<JointId, OtherJointSpec> other_joints;
  std::map<std::string, JointVector> postures;  ///< named joint vectors (radians)
  std::string default_posture;
  /// The link shapes (`shapes:`), zero pose, body frame; empty if the description has none.
  std::vector<LinkShape> shapes;
};

class LegIk;  // pawprint/kinematics/leg_ik.hpp

/// Knee, ball centre and contact point of a leg (body frame, metres).
struct LegPoints {
  Eigen::Vector3d knee_m = Eigen::Vector3d::Zero();  ///< on the J3 axis
  Eigen::Vector3d ball_centre_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d contact_m = Eigen::Vector3d::Zero();  ///< ball centre − radius · body z
};

class RobotModel {
 public:
  /// Builds the model. Throws std::invalid_argument if the description cannot be used (an axis
  /// that is not a unit vector, min ≥ max, legs whose J1 and J2 axes do not intersect, ...).
  explicit RobotModel(RobotDescription description);
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const RobotDescription& description() const { return d_; }
  const LegSpec& leg(Leg leg) const { return d_.legs[static_cast<std::size_t>(leg)]; }
  const HeadSpec& head() const { return d_.head; }
  const CameraSpec& camera() const { return d_.camera; }
  double ball_radius_m() const { return d_.ball_radius_m; }

  /// Limits of any joint (legs, head, tail, mouth). Throws std::out_of_range for JointId::count.
  const JointLimits& limits(JointId joint) const;
  double max_speed_rad_s(JointId joint) const;
  /// `joints` clamped to every limit.
  JointVector clamp(const JointVector& joints) const;
  /// A named posture; throws std::out_of_range naming the known ones if there is none.
  const JointVector& posture(const std::string& name) const;
  /// The description's default standing posture.
  const JointVector& default_posture() const { return posture(d_.default_posture); }

  // Forward kinematics.
  LegPoints leg_points(Leg leg, const LegAngles& angles_rad) const;
  Eigen::Vector3d foot_point(Leg leg, const LegAngles& angles_rad, FootPoint point) const;
  /// The rigid transform of link `index` (0 = j1 .. 2 = j3) of `leg` at `angles_rad`, mapping
  /// zero-pose body coordinates to current body coordinates.
  Eigen::Matrix4d leg_link_transform(Leg leg, const LegAngles& angles_rad, int index) const;
  /// Head link transform (0 = tilt, 1 = pan, 2 = nod), as above.
  Eigen::Matrix4d head_link_transform(const HeadAngles& head, int index) const;
  CameraPose camera_pose(const HeadAngles& head) const;

  /// The exact closed-form IK of one leg (see leg_ik.hpp).
  const LegIk& leg_ik(Leg leg) const { return *ik_[static_cast<std::size_t>(leg)]; }
  IkResult solve_leg(Leg leg, const Eigen::Vector3d& target_m, FootPoint point,
                     const LegAngles& current_rad) const;

  // Mass properties.
  double total_mass_kg() const { return total_mass_kg_; }
  /// Whole-body centre of mass (body frame) at `joints` (legs and head; tail and mouth carry no
  /// moving mass in the description).
  Eigen::Vector3d centre_of_mass(const JointVector& joints) const;

 private:
  RobotDescription d_;
  std::array<std::unique_ptr<LegIk>, 4> ik_;
  double total_mass_kg_ = 0.0;
};

/// The angles of `leg` in a joint vector, and the reverse.
LegAngles leg_angles(const JointVector& joints, Leg leg);
void set_leg_angles(JointVector& joints, Leg leg, const LegAngles& angles_rad);
HeadAngles head_angles(const JointVector& joints);
void set_head_angles(JointVector& joints, const HeadAngles& head);

/// Reads and validates a robot description through ConfigNode. Every problem is reported into
/// `diagnostics` as FILE:LINE:COL: error: key.path: message (unknown keys are errors), all of them
/// in one pass; returns null if there was any error.
std::shared_ptr<const RobotModel> load_robot_model(const std::filesystem::path& file,
                                                   Diagnostics& diagnostics);
/// The same from YAML text (tests); `file_label` names it in messages.
std::shared_ptr<const RobotModel> load_robot_model_text(const std::string& text,
                                                        const std::string& file_label,
                                                        Diagnostics& diagnostics);

/// load_robot_model, but throws ConfigError holding every diagnostic instead of returning null.
std::shared_ptr<const RobotModel> load_robot_model_or_throw(const std::filesystem::path& file);

/// Where the repository's configs/robots/ers7.yaml is, first match of:
/// $PAWPRINT_SOURCE_DIR/configs/robots/ers7.yaml; an installed tool's
/// <prefix>/share/pawprint/robots/ers7.yaml; `source_dir_hint`/configs/robots/ers7.yaml (a
/// compile-time PAWPRINT_SOURCE_DIR, say); configs/robots/ers7.yaml found walking up from the
/// running executable; the same walking up from the current directory. Returns a path even if
/// none exists (the loader then reports it).
std::filesystem::path default_robot_description_path(
    const std::filesystem::path& source_dir_hint = {});

}  // namespace pawprint
