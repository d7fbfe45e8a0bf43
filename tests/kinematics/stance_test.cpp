// SPDX-License-Identifier: Apache-2.0
// Stance (floor from the four balls), support polygon, the balance shift for lifting a paw and
// the choice of the reaching paw.
#include <gtest/gtest.h>

#include "kin_test_support.hpp"
#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/paw_choice.hpp"
#include "pawprint/kinematics/polygon.hpp"
#include "pawprint/kinematics/stance.hpp"

namespace pawprint {
namespace {

using test::ers7;
using test::kDeg;
using test::kMm;

TEST(Polygon, HullAndMargin) {
  const std::vector<Eigen::Vector2d> square = convex_hull(
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {1, 0.5}});  // interior and collinear dropped
  ASSERT_EQ(square.size(), 4u);
  EXPECT_NEAR(polygon_margin(square, {0.5, 0.5}), 0.5, 1e-15);
  EXPECT_NEAR(polygon_margin(square, {0.9, 0.5}), 0.1, 1e-15);
  EXPECT_NEAR(polygon_margin(square, {1.3, 0.5}), -0.3, 1e-15);
  EXPECT_NEAR(polygon_margin(square, {2, 2}), -std::sqrt(2.0), 1e-15);
  const std::vector<Eigen::Vector2d> tri = convex_hull({{0, 0}, {0, 2}, {2, 0}});
  EXPECT_NEAR(polygon_margin(tri, {0.5, 0.5}), 0.5, 1e-15);
}

// docs/background.md §2 ball centres at the zero pose: front (68.97, ±67.20, −134.74), hind
// (−60.47, ±67.20, −135.78) mm. The four are coplanar (left/right symmetric), so the floor is the
// plane through them, 11.7165 mm lower.
TEST(Stance, ZeroPoseFloorFromFacts) {
  const auto m = ers7();
  const Stance s = compute_stance(*m, JointVector{});
  const double pitch = std::atan2(-134.74 + 135.78, 68.97 + 60.47);  // front balls are higher
  const Eigen::Vector3d n(-std::sin(pitch), 0, std::cos(pitch));
  const double height = 11.7165 - n.dot(Eigen::Vector3d(68.97, 67.20, -134.74));
  EXPECT_NEAR(s.pitch_rad, pitch, 1e-4);
  EXPECT_NEAR(s.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.body_height_m, height * kMm, 0.01 * kMm);
  EXPECT_LT((s.floor.normal - n).norm(), 1e-4);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(s.support[i]);
    EXPECT_NEAR(s.clearance_m[i], 0.0, 1e-9);
    EXPECT_NEAR(s.floor.normal.dot(s.contact_m[i]), s.floor.offset_m, 1e-12);
  }
}

// Webots' default posture (J3 = 30°). Independently of the code: the ball centre is the knee
// point plus the KIN foot vector turned by 30° more, forward on the front legs and backward on
// the hind legs: front x = 74 + 65.434·sin(30° − 4.4088°), z = −69.5 − 65.434·cos(…), hind
// x = −74 − 67.647·sin(30° − 11.537°), z = −69.5 − 67.647·cos(…).
TEST(Stance, WebotsDefaultPostureIsLevelSideToSideAndPitchedNoseDown) {
  const auto m = ers7();
  const double af = (30 - 4.4088) * kDeg, ah = (30 - 11.537) * kDeg;
  const double fx = 74 + 65.434 * std::sin(af), fz = -69.5 - 65.434 * std::cos(af);
  const double hx = -74 - 67.647 * std::sin(ah), hz = -69.5 - 67.647 * std::cos(ah);
  const Stance s = compute_stance(*m, m->posture("webots_default"));
  EXPECT_NEAR(s.pitch_rad, std::atan2(fz - hz, fx - hx), 1e-9);
  EXPECT_GT(s.pitch_rad, 0.0);  // nose down, like the proto's 0.05 rad on its own paw spheres
  EXPECT_NEAR(s.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.ball_centre_m[0].x(), fx * kMm, 1e-9);
  EXPECT_NEAR(s.ball_centre_m[3].z(), hz * kMm, 1e-9);
}

// A short leg: the robot rocks onto the three feet of the lower hull that hold the COM, and no
// ball is ever below the floor.
TEST(Stance, UnevenFeetRestOnALowerHullTriangle) {
  const auto m = ers7();
  JointVector q = m->posture("webots_default");
  q[index_of(JointId::lf_j3)] = 50 * kDeg;  // LF paw tucked up a little
  const Stance s = compute_stance(*m, q);
  int supporting = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GE(s.floor.normal.dot(s.ball_centre_m[i]) - s.floor.offset_m,
              m->ball_radius_m() - 1e-9);  // no ball below the floor
    if (s.support[i]) {
      ++supporting;
      EXPECT_NEAR(s.clearance_m[i], 0.0, 1e-9);
    } else {
      EXPECT_GT(s.clearance_m[i], 1e-4);
    }
  }
  EXPECT_EQ(supporting, 3);
  EXPECT_GE(compute_balance(*m, q).margin_m, 0.0);
}

TEST(Stance, ExplicitFeetAndErrors) {
  const auto m = ers7();
  const JointVector q = m->posture("webots_default");
  const Stance three = compute_stance(*m, q, {true, true, true, false});
  EXPECT_FALSE(three.support[3]);
  EXPECT_THROW(compute_stance(*m, q, {true, false, true, false}), std::invalid_argument);
}

TEST(Balance, NeutralStandIsStableOnFourFeet) {
  const auto m = ers7();
  const Balance b = compute_balance(*m, m->default_posture());
  EXPECT_EQ(b.support_polygon_m.size(), 4u);
  EXPECT_GT(b.margin_m, 0.05);
  // The head puts the COM ahead of the body origin (docs/background.md §5 masses, head forward).
  EXPECT_GT(b.com_m.x(), 0.01);
}

// From the neutral stand the COM is outside the triangle of the three other feet when a front
// paw lifts (docs/background.md §9: 7.5 mm outside on a similar model; it tipped over). After the
// shift it is at least the margin inside, checked again from scratch on the new joint angles.
TEST(Balance, LiftingAFrontPawNeedsAndGetsAShift) {
  const auto m = ers7();
  const JointVector stand = m->default_posture();
  for (const Leg lift : {Leg::LF, Leg::RF}) {
    const LiftShift s = shift_for_lift(*m, stand, lift, 0.015);
    ASSERT_TRUE(s.ok()) << leg_name(lift) << ": " << s.reason;
    EXPECT_LT(s.margin_before_m, 0.0) << leg_name(lift);
    EXPECT_GE(s.margin_after_m, 0.015) << leg_name(lift);
    EXPECT_GT(s.shift_m.norm(), 0.02);
    // Independent re-check: the stance and COM of the joints after the shift.
    const Balance after = compute_balance(*m, s.joints_after, lift);
    EXPECT_GE(after.margin_m, 0.015 - 1e-6) << leg_name(lift);
    EXPECT_LT((after.com_m - s.com_after_m).norm(), 1e-12);
    // The three feet stayed on the same floor (moved by −shift in the body frame) ...
    for (const Leg leg : kAllLegs) {
      const LegAngles q = leg_angles(s.joints_after, leg);
      if (leg == lift) {
        EXPECT_EQ(q, leg_angles(stand, leg));
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(leg);
      const Eigen::Vector3d ball = m->foot_point(leg, q, FootPoint::ball_centre);
      EXPECT_LT((ball - s.ball_centre_after_m[i]).norm(), 1e-9);
      EXPECT_LT((ball - (s.stance.ball_centre_m[i] - s.shift_m)).norm(), 1e-9);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(m->leg(leg).joints[k].limits.contains(q[k]));
    }
    // ... and the shift is parallel to it apart from the lowering.
    EXPECT_NEAR(s.stance.floor.normal.dot(s.shift_m), -s.lowered_m, 1e-12);
  }
  // Mirror images.
  const LiftShift l = shift_for_lift(*m, stand, Leg::LF), r = shift_for_lift(*m, stand, Leg::RF);
  EXPECT_NEAR(l.shift_m.y(), -r.shift_m.y(), 1e-6);
  EXPECT_NEAR(l.shift_m.x(), r.shift_m.x(), 1e-6);
}

TEST(Balance, HindPawAlreadyStableNeedsNoShiftForASmallMargin) {
  const auto m = ers7();
  const JointVector stand = m->default_posture();
  const LiftShift s = shift_for_lift(*m, stand, Leg::LH, 0.002);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_GT(s.margin_before_m, 0.002);  // the head-heavy COM sits well inside LF–RF–RH
  EXPECT_EQ(s.shift_m, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < kJointCount; ++i) EXPECT_NEAR(s.joints_after[i], stand[i], 1e-12);
  // A larger margin needs a shift, again verified from scratch.
  const LiftShift big = shift_for_lift(*m, stand, Leg::LH, 0.015);
  ASSERT_TRUE(big.ok()) << big.reason;
  EXPECT_GE(compute_balance(*m, big.joints_after, Leg::LH).margin_m, 0.015 - 1e-6);
}

TEST(Balance, ImpossibleMargins) {
  const auto m = ers7();
  const LiftShift s = shift_for_lift(*m, m->default_posture(), Leg::LF, 0.2);
  EXPECT_EQ(s.status, ShiftStatus::margin_too_large);
  EXPECT_NE(s.reason.find("inradius"), std::string::npos) << s.reason;
  EXPECT_EQ(s.joints_after, m->default_posture());
  // Feasible margin but no lowering allowed and legs nearly straight: the IK says no.
  const LiftShift stiff = shift_for_lift(*m, m->default_posture(), Leg::LF, 0.015, 0.0);
  EXPECT_EQ(stiff.status, ShiftStatus::joint_limit);
  EXPECT_FALSE(stiff.reason.empty());
}

// Floor targets near each front paw, and one out of reach of both.
TEST(NearestPaw, PicksTheReachablePawAndSaysWhy) {
  const auto m = ers7();
  const JointVector stand = m->default_posture();
  const Stance s = compute_stance(*m, stand);
  const Eigen::Vector3d lf = s.contact_m[static_cast<std::size_t>(Leg::LF)];
  const Eigen::Vector3d rf = s.contact_m[static_cast<std::size_t>(Leg::RF)];
  const FloorFrame f = floor_frame(s.floor);

  const PawChoice left = choose_reaching_paw(*m, stand, lf - 0.01 * f.e1);
  ASSERT_TRUE(left.chosen.has_value()) << left.reason;
  EXPECT_EQ(*left.chosen, Leg::LF) << left.reason;
  EXPECT_TRUE(left.options[0].usable);
  EXPECT_LT(left.options[0].distance_m, left.options[1].distance_m);
  EXPECT_NE(left.reason.find("RF"), std::string::npos) << "why not the other: " << left.reason;
  // The chosen solution really puts the contact on the target after the shift.
  const PawOption& o = left.options[0];
  const Eigen::Vector3d ball = m->foot_point(Leg::LF, o.reach.angles_rad, FootPoint::ball_centre);
  EXPECT_LT((ball + o.balance.shift_m - m->ball_radius_m() * o.balance.stance.floor.normal -
             (lf - 0.01 * f.e1))
                .norm(),
            1e-9);

  const PawChoice right = choose_reaching_paw(*m, stand, rf - 0.01 * f.e1);
  ASSERT_TRUE(right.chosen.has_value()) << right.reason;
  EXPECT_EQ(*right.chosen, Leg::RF) << right.reason;

  const PawChoice none = choose_reaching_paw(*m, stand, f.origin + 0.5 * f.e1);
  EXPECT_FALSE(none.chosen.has_value());
  EXPECT_NE(none.options[0].reason.find("cannot reach"), std::string::npos) << none.reason;
  EXPECT_NE(none.options[1].reason.find("cannot reach"), std::string::npos) << none.reason;
}

TEST(ViewGeometry, CameraAndFloorTogether) {
  const auto m = ers7();
  const JointVector stand = m->default_posture();
  const HeadAngles head{-0.4, 0.2, 0.1};
  const ViewGeometry v = view_geometry(*m, stand, head);
  EXPECT_LT((v.camera.position_m - m->camera_pose(head).position_m).norm(), 1e-15);
  JointVector with_head = stand;
  set_head_angles(with_head, head);
  const Stance s = compute_stance(*m, with_head);
  EXPECT_LT((v.floor.normal - s.floor.normal).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(v.floor.offset_m, s.floor.offset_m);
  // The camera is above the floor and the optical axis of a downward head meets it.
  EXPECT_GT(v.floor.normal.dot(v.camera.position_m) - v.floor.offset_m, 0.15);
  EXPECT_LT(v.floor.normal.dot(v.camera.axes.col(2)), 0.0);
}

}  // namespace
}  // namespace pawprint
