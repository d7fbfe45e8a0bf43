// SPDX-License-Identifier: Apache-2.0
// Orocos KDL as an independent forward kinematics:
//  1. chains built by KDL from the same description (its own frame algebra) must agree with
//     RobotModel to < 1e-9 m;
//  2. chains built from Tekkotsu's ERS-7.kin Denavit–Hartenberg table (typed in below from the
//     source, not from our YAML) must agree too: that checks the description itself, its signs
//     and its zero pose, against a second source.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "kin_test_support.hpp"

namespace pawprint {
namespace {

using test::ers7;
using test::kDeg;
using test::kMm;

KDL::Vector kv(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }
Eigen::Vector3d ev(const KDL::Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// Every segment frame stays aligned with the body frame at the zero pose: a joint is a rotation
// about its axis line, and the tip segment carries the zero-pose point.
KDL::Chain chain_from_description(const std::array<JointSpec, 3>& joints,
                                  const Eigen::Vector3d& tip_zero) {
  KDL::Chain chain;
  for (const JointSpec& j : joints) {
    chain.addSegment(KDL::Segment(KDL::Joint(kv(j.point_m), kv(j.axis), KDL::Joint::RotAxis)));
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(kv(tip_zero))));
  return chain;
}

// KIN (Tekkotsu KinematicJoint): T = Rz(θ)·Tz(d)·Tx(r)·Rx(α), then Rz(q) — KDL's Frame::DH.
struct Dh {
  double theta_deg, d_mm, alpha_deg, r_mm;
};
KDL::Frame dh(const Dh& p) {
  return KDL::Frame::DH(p.r_mm * kMm, p.alpha_deg * kDeg, p.d_mm * kMm, p.theta_deg * kDeg);
}
KDL::Chain chain_from_kin(const std::array<Dh, 3>& joints, const std::vector<Dh>& tip) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), dh(joints[0])));
  for (int k = 1; k < 3; ++k)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), dh(joints[k])));
  KDL::Frame f = KDL::Frame::Identity();
  for (const Dh& t : tip) f = f * dh(t);
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), f));
  return chain;
}

// Tekkotsu project/ms/config/ERS-7.kin (commit 6b7ea9af): θ, d, α, r of the three leg joints and
// of the foot frame (θ = foot angle, d = lateral 4.7 mm, r = distance to the ball centre).
const std::array<std::array<Dh, 3>, 4> kKinLegs{{
    {{{0, 0, 90, 65}, {-90, -62.5, -90, 0}, {0, 9, 90, 69.5}}},   // LFr
    {{{0, 0, 90, 65}, {-90, 62.5, 90, 0}, {0, -9, -90, 69.5}}},   // RFr
    {{{0, 0, -90, -65}, {90, 62.5, 90, 0}, {0, -9, -90, 69.5}}},  // LBk
    {{{0, 0, -90, -65}, {90, -62.5, -90, 0}, {0, 9, 90, 69.5}}},  // RBk
}};
const std::array<Dh, 4> kKinFeet{{{-4.4088, -4.7, 0, 65.434},
                                  {-4.4088, 4.7, 0, 65.434},
                                  {-11.537, 4.7, 180, 67.647},
                                  {-11.537, -4.7, 180, 67.647}}};

double fk_error(const KDL::Chain& chain, const Eigen::Vector3d& want, const LegAngles& q) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::JntArray j(chain.getNrOfJoints());
  for (unsigned i = 0; i < chain.getNrOfJoints(); ++i) j(i) = q[i];
  KDL::Frame out;
  EXPECT_GE(fk.JntToCart(j, out), 0);
  return (ev(out.p) - want).norm();
}

TEST(Kdl, LegChainsFromTheDescriptionAgree) {
  const auto m = ers7();
  std::mt19937 rng(11);
  for (const Leg leg : kAllLegs) {
    const KDL::Chain chain = chain_from_description(m->leg(leg).joints, m->leg(leg).ball_centre_m);
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const LegAngles q = test::random_leg_angles(*m, leg, rng);
      worst = std::max(worst, fk_error(chain, m->foot_point(leg, q, FootPoint::ball_centre), q));
    }
    EXPECT_LT(worst, 1e-9) << leg_name(leg);
  }
}

TEST(Kdl, LegChainsFromTekkotsuKinAgree) {
  const auto m = ers7();
  std::mt19937 rng(12);
  for (const Leg leg : kAllLegs) {
    const std::size_t i = static_cast<std::size_t>(leg);
    // KIN's foot frame is a fourth "joint" at q = 0: its θ is folded into the tip frame.
    KDL::Chain chain;
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), dh(kKinLegs[i][0])));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), dh(kKinLegs[i][1])));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), dh(kKinLegs[i][2])));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), dh(kKinFeet[i])));
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const LegAngles q = test::random_leg_angles(*m, leg, rng);
      worst = std::max(worst, fk_error(chain, m->foot_point(leg, q, FootPoint::ball_centre), q));
    }
    EXPECT_LT(worst, 1e-9) << leg_name(leg);
  }
}

TEST(Kdl, CameraChainFromTekkotsuKinAgrees) {
  const auto m = ers7();
  // NECK:tilt, NECK:pan, NECK:nod, then the camera branch: a fixed revolute frame and the
  // prismatic CameraFrame at q = 0 (its z = optical axis, x = image right, y = image down).
  const KDL::Chain chain = chain_from_kin({{{0, 19.5, 90, 67.5}, {0, 0, -90, 0}, {0, 80, 90, 0}}},
                                          {{-90, 0, -90, 14.6}, {-90, 81.06, 0, 0}});
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937 rng(13);
  double worst_p = 0.0, worst_r = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const HeadAngles h = test::random_head(*m, rng);
    KDL::JntArray q(3);
    q(0) = h.tilt_rad;
    q(1) = h.pan_rad;
    q(2) = h.nod_rad;
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(q, f), 0);
    const CameraPose c = m->camera_pose(h);
    worst_p = std::max(worst_p, (ev(f.p) - c.position_m).norm());
    for (int k = 0; k < 3; ++k) {
      const KDL::Vector col = f.M * KDL::Vector(k == 0, k == 1, k == 2);
      worst_r = std::max(worst_r, (ev(col) - c.axes.col(k)).norm());
    }
  }
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
}

TEST(Kdl, HeadChainFromTheDescriptionAgrees) {
  const auto m = ers7();
  const KDL::Chain chain = chain_from_description(m->head().joints, m->head().camera_position_m);
  std::mt19937 rng(14);
  for (int i = 0; i < 2000; ++i) {
    const HeadAngles h = test::random_head(*m, rng);
    ASSERT_LT(
        fk_error(chain, m->camera_pose(h).position_m, LegAngles(h.tilt_rad, h.pan_rad, h.nod_rad)),
        1e-9);
  }
}

}  // namespace
}  // namespace pawprint
