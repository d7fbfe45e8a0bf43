// SPDX-License-Identifier: Apache-2.0
// The shipped ERS-7 description against the independent numbers of docs/background.md §2, and
// the sign conventions of its §1.
#include <gtest/gtest.h>

#include "kin_test_support.hpp"
#include "pawprint/kinematics/leg_ik.hpp"

namespace pawprint {
namespace {

using test::ers7;
using test::kDeg;
using test::kMm;
using test::mm;

// docs/background.md §2 gives these to 0.01 mm.
constexpr double kFactsTol = 0.006 * kMm;

void expect_near(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double tol,
                 const std::string& what) {
  EXPECT_LT((got - want).norm(), tol) << what << ": got " << got.transpose() / kMm << " mm, want "
                                      << want.transpose() / kMm << " mm";
}

TEST(RobotModel, ZeroPoseBallCentresMatchFacts) {
  const auto m = ers7();
  const LegAngles zero = LegAngles::Zero();
  expect_near(m->leg_points(Leg::LF, zero).ball_centre_m, mm(68.97, 67.20, -134.74), kFactsTol,
              "LF");
  expect_near(m->leg_points(Leg::RF, zero).ball_centre_m, mm(68.97, -67.20, -134.74), kFactsTol,
              "RF");
  expect_near(m->leg_points(Leg::LH, zero).ball_centre_m, mm(-60.47, 67.20, -135.78), kFactsTol,
              "LH");
  expect_near(m->leg_points(Leg::RH, zero).ball_centre_m, mm(-60.47, -67.20, -135.78), kFactsTol,
              "RH");
}

TEST(RobotModel, ZeroPoseKneesAndContactsMatchFacts) {
  const auto m = ers7();
  const LegAngles zero = LegAngles::Zero();
  // Knee axis point = shoulder (±65, ±62.5, 0) + (±9, ±4.7, −69.5) (background.md §2).
  expect_near(m->leg_points(Leg::LF, zero).knee_m, mm(74, 67.2, -69.5), 1e-12, "LF knee");
  expect_near(m->leg_points(Leg::RH, zero).knee_m, mm(-74, -67.2, -69.5), 1e-12, "RH knee");
  // Contact z = ball centre − 11.72 mm: front −146.46, hind −147.50 (background.md §2).
  EXPECT_NEAR(m->leg_points(Leg::RF, zero).contact_m.z(), -146.46 * kMm, kFactsTol);
  EXPECT_NEAR(m->leg_points(Leg::LH, zero).contact_m.z(), -147.50 * kMm, kFactsTol);
  EXPECT_NEAR(m->ball_radius_m(), 23.433 / 2 * kMm, 1e-12);
}

TEST(RobotModel, LeftAndRightAreMirrorImages) {
  const auto m = ers7();
  std::mt19937 rng(7);
  const Eigen::Vector3d flip(1, -1, 1);
  for (int i = 0; i < 2000; ++i) {
    for (const auto& [left, right] : {std::pair{Leg::LF, Leg::RF}, std::pair{Leg::LH, Leg::RH}}) {
      const LegAngles q = test::random_leg_angles(*m, left, rng);
      const LegPoints l = m->leg_points(left, q);
      const LegPoints r = m->leg_points(right, q);
      ASSERT_LT((r.ball_centre_m - l.ball_centre_m.cwiseProduct(flip)).norm(), 1e-12);
      ASSERT_LT((r.knee_m - l.knee_m.cwiseProduct(flip)).norm(), 1e-12);
    }
  }
}

// docs/background.md §1: rotator + swings the paw away from the body (forward on the front legs,
// backward on the hind legs); elevator + lifts it outward; knee + bends the knee.
TEST(RobotModel, JointSignConventions) {
  const auto m = ers7();
  const double d = 0.1;
  for (const Leg leg : kAllLegs) {
    const Eigen::Vector3d p0 = m->leg_points(leg, LegAngles::Zero()).ball_centre_m;
    const Eigen::Vector3d p1 = m->leg_points(leg, LegAngles(d, 0, 0)).ball_centre_m;
    const Eigen::Vector3d p2 = m->leg_points(leg, LegAngles(0, d, 0)).ball_centre_m;
    const Eigen::Vector3d p3 = m->leg_points(leg, LegAngles(0, 0, d)).ball_centre_m;
    const double away = is_front(leg) ? 1.0 : -1.0;  // "away from the body" along x
    const double out = is_left(leg) ? 1.0 : -1.0;
    EXPECT_GT(away * (p1.x() - p0.x()), 0.0) << leg_name(leg) << " j1";
    EXPECT_GT(out * (p2.y() - p0.y()), 0.0) << leg_name(leg) << " j2";
    EXPECT_GT(p2.z(), p0.z()) << leg_name(leg) << " j2 lifts";
    EXPECT_GT(away * (p3.x() - p0.x()), 0.0) << leg_name(leg) << " j3";
    // Bending: the shank leans toward the body at 0, so the leg is longest at a small positive
    // knee angle (docs/background.md §6: 11.8° front, 18.9° hind); beyond it + folds the leg up.
    const Eigen::Vector3d s = m->leg_ik(leg).intersection_m();
    const Eigen::Vector3d b30 = m->leg_points(leg, LegAngles(0, 0, 30 * kDeg)).ball_centre_m;
    const Eigen::Vector3d b40 = m->leg_points(leg, LegAngles(0, 0, 40 * kDeg)).ball_centre_m;
    EXPECT_GT(b40.z(), b30.z()) << leg_name(leg) << " j3 lifts the paw";
    EXPECT_LT((b40 - s).norm(), (b30 - s).norm()) << leg_name(leg) << " j3 folds the leg";
    double longest = 0.0, at = 0.0;
    for (int i = 0; i <= 4000; ++i) {
      const double q3 = (-10 + 40.0 * i / 4000) * kDeg;
      const double len = (m->leg_points(leg, LegAngles(0, 0, q3)).ball_centre_m - s).norm();
      if (len > longest) longest = len, at = q3;
    }
    EXPECT_NEAR(at, (is_front(leg) ? 11.787 : 18.916) * kDeg, 0.02 * kDeg) << leg_name(leg);
  }
}

TEST(RobotModel, LimitsAndSpeedsAreInfoOutputRanges) {
  const auto m = ers7();
  auto expect_limits = [&](JointId j, double lo_deg, double hi_deg) {
    EXPECT_NEAR(m->limits(j).min_rad, lo_deg * kDeg, 1e-12) << joint_name(j);
    EXPECT_NEAR(m->limits(j).max_rad, hi_deg * kDeg, 1e-12) << joint_name(j);
  };
  expect_limits(JointId::lf_j1, -115, 130);
  expect_limits(JointId::rf_j1, -115, 130);
  expect_limits(JointId::lh_j1, -130, 115);
  expect_limits(JointId::rh_j2, -10, 88);
  expect_limits(JointId::lf_j3, -25, 122);
  expect_limits(JointId::head_tilt, -75, 0);
  expect_limits(JointId::head_pan, -88, 88);
  expect_limits(JointId::head_nod, -15, 45);
  expect_limits(JointId::tail_tilt, 5, 60);
  expect_limits(JointId::mouth, -55, -3);
  EXPECT_DOUBLE_EQ(m->max_speed_rad_s(JointId::rh_j1), 4.86510529);
  EXPECT_DOUBLE_EQ(m->max_speed_rad_s(JointId::head_pan), 10.0574598);
  EXPECT_THROW(m->limits(JointId::count), std::out_of_range);
  JointVector wild{};
  wild.fill(10.0);
  const JointVector c = m->clamp(wild);
  EXPECT_NEAR(c[index_of(JointId::lf_j2)], 88 * kDeg, 1e-12);
  EXPECT_NEAR(c[index_of(JointId::head_tilt)], 0.0, 1e-12);
}

TEST(RobotModel, MassesAndCentreOfMass) {
  const auto m = ers7();
  EXPECT_NEAR(m->total_mass_kg(), 1.628, 1e-9);  // docs/background.md §5
  // By hand from the description's masses at the zero pose (x: only the head chain and the tail
  // break the fore–aft symmetry; z: trunk −20, head chain up to 114, legs down to −109.5 mm):
  //   x = (−0.006·102 + 0.015·67.5 + 0.01·67.5 + 0.19·107.5 + 0.01·56.5) / 1.628 = 13.5537 mm
  //   z = (−0.613·20 + 0.006·33 + 0.015·19.5 + 0.01·99.5 + 0.19·99.5 + 0.01·114
  //        − 4·0.073·(40 + 109.5)) / 1.628 = −21.1201 mm
  const Eigen::Vector3d com = m->centre_of_mass(JointVector{});
  EXPECT_NEAR(com.x(), 13.5537 * kMm, 1e-4 * kMm);
  EXPECT_NEAR(com.y(), 0.0, 1e-12);
  EXPECT_NEAR(com.z(), -21.1201 * kMm, 1e-4 * kMm);
  // Looking down moves the head (and the COM) forward and down.
  JointVector down{};
  down[index_of(JointId::head_tilt)] = -60 * kDeg;
  EXPECT_LT(m->centre_of_mass(down).z(), com.z());
  // Swinging both front legs forward moves the COM forward.
  JointVector reach{};
  reach[index_of(JointId::lf_j1)] = reach[index_of(JointId::rf_j1)] = 60 * kDeg;
  EXPECT_GT(m->centre_of_mass(reach).x(), com.x());
}

TEST(RobotModel, Postures) {
  const auto m = ers7();
  const JointVector& w = m->posture("webots_default");
  EXPECT_NEAR(w[index_of(JointId::rh_j3)], 30 * kDeg, 1e-12);
  EXPECT_NEAR(w[index_of(JointId::head_tilt)], -30 * kDeg, 1e-12);
  EXPECT_NEAR(w[index_of(JointId::tail_tilt)], 5 * kDeg, 1e-12);  // 0 is below its limit
  EXPECT_EQ(&m->default_posture(), &w);
  EXPECT_NEAR(m->posture("tekkotsu_stand")[index_of(JointId::lh_j3)], 0.678121, 1e-12);
  EXPECT_THROW(m->posture("sit"), std::out_of_range);
}

}  // namespace
}  // namespace pawprint
