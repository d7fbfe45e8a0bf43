// SPDX-License-Identifier: Apache-2.0
// The exact leg IK: round trips, branch choice, statuses, and that no input gives NaN or angles
// outside the limits.
#include <gtest/gtest.h>

#include <limits>

#include "kin_test_support.hpp"
#include "pawprint/kinematics/leg_ik.hpp"

namespace pawprint {
namespace {

using test::ers7;
using test::kDeg;
using test::kMm;

bool in_limits(const RobotModel& m, Leg leg, const LegAngles& q) {
  for (int k = 0; k < 3; ++k) {
    if (!m.leg(leg).joints[k].limits.contains(q[k])) return false;
  }
  return true;
}

// ≥ 10,000 random joint sets inside the limits per leg: FK → IK (seeded with the true angles)
// → FK reproduces the point to < 1e-9 m and the angles themselves.
TEST(LegIk, RoundTripReproducesPointAndAngles) {
  const auto m = ers7();
  std::mt19937 rng(1234);
  for (const Leg leg : kAllLegs) {
    double worst_m = 0.0, worst_rad = 0.0;
    for (int i = 0; i < 10000; ++i) {
      const LegAngles q = test::random_leg_angles(*m, leg, rng);
      const Eigen::Vector3d p = m->foot_point(leg, q, FootPoint::ball_centre);
      const IkResult r = m->solve_leg(leg, p, FootPoint::ball_centre, q);
      ASSERT_EQ(r.status, IkStatus::ok) << leg_name(leg) << " q=" << q.transpose();
      const double err = (m->foot_point(leg, r.angles_rad, FootPoint::ball_centre) - p).norm();
      worst_m = std::max(worst_m, err);
      worst_rad = std::max(worst_rad, (r.angles_rad - q).cwiseAbs().maxCoeff());
      ASSERT_LT(err, 1e-9);
      ASSERT_LE(r.residual_m, 1e-9);
      ASSERT_TRUE(in_limits(*m, leg, r.angles_rad));
    }
    EXPECT_LT(worst_rad, 1e-8) << leg_name(leg);  // 1.2e-10 seen, near straight knees
    char worst[32];
    std::snprintf(worst, sizeof worst, "%.3g", worst_m);
    RecordProperty(std::string(leg_name(leg)) + "_worst_m", worst);
    std::snprintf(worst, sizeof worst, "%.3g", worst_rad);
    RecordProperty(std::string(leg_name(leg)) + "_worst_rad", worst);
  }
}

// The same targets from a fixed standing seed: the solver must still find an in-limit solution
// every time (it may be another branch), exactly.
TEST(LegIk, RoundTripFromStandingSeedAlwaysSucceeds) {
  const auto m = ers7();
  std::mt19937 rng(99);
  const JointVector stand = m->default_posture();
  for (const Leg leg : kAllLegs) {
    const LegAngles seed = leg_angles(stand, leg);
    for (int i = 0; i < 10000; ++i) {
      const LegAngles q = test::random_leg_angles(*m, leg, rng);
      const Eigen::Vector3d p = m->foot_point(leg, q, FootPoint::contact);
      const IkResult r = m->solve_leg(leg, p, FootPoint::contact, seed);
      ASSERT_EQ(r.status, IkStatus::ok) << leg_name(leg) << " q=" << q.transpose();
      ASSERT_LT((m->foot_point(leg, r.angles_rad, FootPoint::contact) - p).norm(), 1e-9);
      ASSERT_TRUE(in_limits(*m, leg, r.angles_rad));
    }
  }
}

// Every unconstrained solution is a true solution, and seeding next to any in-limit solution
// returns that one (closest branch).
TEST(LegIk, BranchClosestToCurrentAngles) {
  const auto m = ers7();
  std::mt19937 rng(5);
  int multi = 0;
  for (const Leg leg : kAllLegs) {
    for (int i = 0; i < 2000; ++i) {
      const LegAngles q = test::random_leg_angles(*m, leg, rng);
      const Eigen::Vector3d p = m->foot_point(leg, q, FootPoint::ball_centre);
      std::array<LegAngles, 4> sols;
      const int n = m->leg_ik(leg).all_solutions(p, sols);
      ASSERT_GE(n, 1);
      int inside = 0;
      for (int k = 0; k < n; ++k) {
        ASSERT_LT((m->foot_point(leg, sols[k], FootPoint::ball_centre) - p).norm(), 1e-9);
        // Map into the limits' representation before testing.
        LegAngles s = sols[k];
        for (int j = 0; j < 3; ++j) {
          const JointLimits& l = m->leg(leg).joints[j].limits;
          while (s[j] < l.min_rad) s[j] += 2 * M_PI;
          while (s[j] > l.max_rad) s[j] -= 2 * M_PI;
        }
        if (!in_limits(*m, leg, s)) continue;
        ++inside;
        const LegAngles near = s + LegAngles::Constant(1e-4);
        const IkResult r = m->solve_leg(leg, p, FootPoint::ball_centre, near);
        ASSERT_TRUE(r.ok());
        EXPECT_LT((r.angles_rad - s).norm(), 1e-6) << leg_name(leg) << " branch " << k;
      }
      if (inside >= 2) ++multi;
    }
  }
  EXPECT_GT(multi, 100) << "too few targets with two in-limit branches to test the choice";
}

TEST(LegIk, UnreachableTargetsGiveOutOfReachAndNoCommand) {
  const auto m = ers7();
  const LegAngles current(0.1, 0.2, 0.3);
  for (const Leg leg : kAllLegs) {
    const LegIk& ik = m->leg_ik(leg);
    // Independent reach: the largest |ball − S| over a fine sweep of the knee angle.
    double max_reach = 0.0, min_reach = 1.0;
    for (int i = 0; i <= 200000; ++i) {
      const double q3 = -M_PI + 2 * M_PI * i / 200000.0;
      const double r =
          (m->foot_point(leg, LegAngles(0, 0, q3), FootPoint::ball_centre) - ik.intersection_m())
              .norm();
      max_reach = std::max(max_reach, r);
      min_reach = std::min(min_reach, r);
    }
    EXPECT_NEAR(ik.max_reach_m(), max_reach, 1e-9);
    EXPECT_NEAR(ik.min_reach_m(), min_reach, 1e-9);
    const Eigen::Vector3d far = ik.intersection_m() + Eigen::Vector3d(0.1, 0.05, -0.3);
    const IkResult r = m->solve_leg(leg, far, FootPoint::ball_centre, current);
    EXPECT_EQ(r.status, IkStatus::out_of_reach);
    EXPECT_EQ(r.angles_rad, current);
    EXPECT_NEAR(r.residual_m, (far - ik.intersection_m()).norm() - max_reach, 1e-9);
    // At the shoulder itself (closer than the folded leg).
    const IkResult in = m->solve_leg(leg, ik.intersection_m(), FootPoint::ball_centre, current);
    EXPECT_EQ(in.status, IkStatus::out_of_reach);
    EXPECT_NEAR(in.residual_m, min_reach, 1e-9);
  }
}

// Reachable by the geometry but only with angles outside the limits: joint_limit, no command.
TEST(LegIk, OutOfLimitTargetsGiveJointLimit) {
  const auto m = ers7();
  const LegAngles current(0.0, 0.0, 0.5);
  int tested = 0;
  for (const Leg leg : kAllLegs) {
    // Elevator 40° inward (limit −10°), knee bent backwards (limit −25°), rotator beyond its range.
    for (const LegAngles& q : {LegAngles(0, -40 * kDeg, 0.3), LegAngles(0.2, 0.1, -60 * kDeg),
                               LegAngles(is_front(leg) ? -150 * kDeg : 150 * kDeg, 0.2, 0.4)}) {
      const Eigen::Vector3d p = m->foot_point(leg, q, FootPoint::ball_centre);
      std::array<LegAngles, 4> sols;
      const int n = m->leg_ik(leg).all_solutions(p, sols);
      bool any_inside = false;
      for (int k = 0; k < n; ++k) {
        LegAngles s = sols[k];
        for (int j = 0; j < 3; ++j) {
          const JointLimits& l = m->leg(leg).joints[j].limits;
          while (s[j] < l.min_rad) s[j] += 2 * M_PI;
          while (s[j] > l.max_rad) s[j] -= 2 * M_PI;
        }
        any_inside = any_inside || in_limits(*m, leg, s);
      }
      if (any_inside) continue;  // this q has an in-limit twin: not a joint-limit case
      ++tested;
      const IkResult r = m->solve_leg(leg, p, FootPoint::ball_centre, current);
      EXPECT_EQ(r.status, IkStatus::joint_limit) << leg_name(leg) << " " << q.transpose();
      EXPECT_EQ(r.angles_rad, current);
      EXPECT_GT(r.residual_m, 1e-4);
    }
  }
  EXPECT_GE(tested, 8);
}

TEST(LegIk, NeverNaNNeverOutsideLimits) {
  const auto m = ers7();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> box(-0.16, 0.16);  // around the shoulder
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int ok = 0, joint_limit = 0, out = 0;
  for (const Leg leg : kAllLegs) {
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d t =
          m->leg_ik(leg).intersection_m() + Eigen::Vector3d(box(rng), box(rng), box(rng));
      const LegAngles current(box(rng) * 10, box(rng) * 10, box(rng) * 10);  // even out of range
      const IkResult r = m->solve_leg(leg, t, FootPoint::contact, current);
      ASSERT_TRUE(r.angles_rad.allFinite());
      ASSERT_TRUE(in_limits(*m, leg, r.angles_rad));
      ASSERT_FALSE(std::isnan(r.residual_m));
      if (r.ok()) {
        ASSERT_LT((m->foot_point(leg, r.angles_rad, FootPoint::contact) - t).norm(), 1e-9);
        ++ok;
      } else {
        (r.status == IkStatus::joint_limit ? joint_limit : out)++;
      }
    }
    for (const Eigen::Vector3d& t : {Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0, inf, -0.1)}) {
      const IkResult r = m->solve_leg(leg, t, FootPoint::ball_centre, LegAngles(nan, 0, inf));
      EXPECT_EQ(r.status, IkStatus::out_of_reach);
      EXPECT_TRUE(r.angles_rad.allFinite());
      EXPECT_TRUE(in_limits(*m, leg, r.angles_rad));
    }
  }
  // The box covers all three outcomes.
  EXPECT_GT(ok, 1000);
  EXPECT_GT(joint_limit, 1000);
  EXPECT_GT(out, 1000);
}

TEST(LegIk, TargetsOnTheLimitsAreOk) {
  const auto m = ers7();
  for (const Leg leg : kAllLegs) {
    const auto& j = m->leg(leg).joints;
    for (const LegAngles& q :
         {LegAngles(j[0].limits.min_rad, j[1].limits.min_rad, j[2].limits.min_rad),
          LegAngles(j[0].limits.max_rad, j[1].limits.max_rad, j[2].limits.max_rad),
          LegAngles(0.0, j[1].limits.min_rad, j[2].limits.max_rad)}) {
      const Eigen::Vector3d p = m->foot_point(leg, q, FootPoint::ball_centre);
      const IkResult r = m->solve_leg(leg, p, FootPoint::ball_centre, q);
      ASSERT_EQ(r.status, IkStatus::ok) << leg_name(leg) << " " << q.transpose();
      EXPECT_LT((r.angles_rad - q).norm(), 1e-7);
      EXPECT_TRUE(in_limits(*m, leg, r.angles_rad));
    }
  }
}

TEST(LegIk, ContactPointIsBallMinusRadiusAlongBodyZ) {
  const auto m = ers7();
  const LegAngles q(0.3, 0.2, 0.9);
  const Eigen::Vector3d ball = m->foot_point(Leg::LH, q, FootPoint::ball_centre);
  const Eigen::Vector3d contact = m->foot_point(Leg::LH, q, FootPoint::contact);
  EXPECT_LT((ball - contact - Eigen::Vector3d(0, 0, m->ball_radius_m())).norm(), 1e-15);
  const IkResult r = m->solve_leg(Leg::LH, contact, FootPoint::contact, q);
  ASSERT_TRUE(r.ok());
  EXPECT_LT((r.angles_rad - q).norm(), 1e-9);
}

}  // namespace
}  // namespace pawprint
