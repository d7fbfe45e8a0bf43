// SPDX-License-Identifier: Apache-2.0
// Value types shared by every stage. SI units: metres, radians, seconds.
// Frames: "body" is the ERS-7 body frame of docs/background.md §1 (origin at the centre of the four
// J1 anchors, x forward, y left, z up).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace pawprint {

/// The four legs. Front legs reach marks; hind legs only stand.
enum class Leg : std::uint8_t { LF = 0, RF = 1, LH = 2, RH = 3 };
inline constexpr std::array<Leg, 4> kAllLegs{Leg::LF, Leg::RF, Leg::LH, Leg::RH};
std::string_view leg_name(Leg leg);  ///< "LF", "RF", "LH", "RH"
std::optional<Leg> leg_from_name(std::string_view name);
inline bool is_front(Leg leg) { return leg == Leg::LF || leg == Leg::RF; }
inline bool is_left(Leg leg) { return leg == Leg::LF || leg == Leg::LH; }

/// Every commandable ERS-7 joint. Leg joints: j1 rotator, j2 elevator (abductor), j3 knee.
enum class JointId : std::uint8_t {
  head_tilt,
  head_pan,
  head_nod,
  lf_j1,
  lf_j2,
  lf_j3,
  rf_j1,
  rf_j2,
  rf_j3,
  lh_j1,
  lh_j2,
  lh_j3,
  rh_j1,
  rh_j2,
  rh_j3,
  tail_tilt,
  tail_pan,
  mouth,
  count
};
inline constexpr std::size_t kJointCount = static_cast<std::size_t>(JointId::count);
std::string_view joint_name(JointId joint);  ///< snake_case, e.g. "lf_j2", "head_pan"
std::optional<JointId> joint_from_name(std::string_view name);
/// Joint `index` (0 = j1 .. 2 = j3) of `leg`.
JointId leg_joint(Leg leg, int index);
inline std::size_t index_of(JointId joint) { return static_cast<std::size_t>(joint); }

/// One value per joint, indexed by JointId (radians).
using JointVector = std::array<double, kJointCount>;

/// Head joint angles in radians (+tilt looks up, +pan looks left, +nod looks up).
struct HeadAngles {
  double tilt_rad = 0.0;
  double pan_rad = 0.0;
  double nod_rad = 0.0;
};

/// A leg's three joint angles (j1 rotator, j2 elevator, j3 knee), radians.
using LegAngles = Eigen::Vector3d;

}  // namespace pawprint
