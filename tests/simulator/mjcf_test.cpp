// SPDX-License-Identifier: Apache-2.0
// The MJCF builder is plain text work (pawprint/sim/mjcf.hpp): these check the generated XML of a
// small world, most without compiling it in MuJoCo.
#include <gtest/gtest.h>

#include <string>

#include <cstring>

#include <mujoco/mjdata.h>
#include <mujoco/mjmodel.h>

#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/sim/mjcf.hpp"
#include "pawprint/sim/simulator.hpp"
#include "robot_fixture.hpp"

namespace pawprint::sim {
namespace {

std::shared_ptr<const RobotModel> robot() { return test::ers7(); }

World small_world() {
  World w;
  w.name = "small";
  w.floor.kind = FloorKind::checker;
  w.floor.tile_m = 0.25;
  Mark mark;
  mark.name = "red";
  mark.shape = MarkShape::disc;
  mark.size_m = 0.5;  // numbers exact in binary: the text is short
  mark.position_m = {0.125, -0.5};
  w.marks.push_back(mark);
  Distractor glare;
  glare.name = "spot";
  glare.kind = DistractorKind::blob;
  w.distractors.push_back(glare);
  return w;
}

/// A body's index by name, from the model's name table (MuJoCo's functions stay private to
/// pawprint_sim), −1 if none.
int body_named(const mjModel_* m, const char* name) {
  for (int b = 0; b < m->nbody; ++b)
    if (std::strcmp(m->names + m->name_bodyadr[b], name) == 0) return b;
  return -1;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Mjcf, SmallWorldHasTheFloorTheMarkAndTheDistractor) {
  SimOptions o;
  o.timestep_s = 0.0078125;
  o.friction = 0.75;
  const std::string x = build_mjcf(*robot(), small_world(), o, Eigen::Vector3d(0, 0, 0.2),
                                   Eigen::Quaterniond::Identity());
  EXPECT_EQ(x.rfind("<mujoco model=\"", 0), 0u) << x.substr(0, 80);
  EXPECT_NE(x.find("</mujoco>\n"), std::string::npos);
  EXPECT_NE(x.find("<option timestep=\"0.0078125\" integrator=\"Euler\"/>"), std::string::npos);
  // Checker floor: 2×2 squares per repetition, so 1 / (2 · 0.25 m) repetitions per metre.
  EXPECT_NE(x.find("builtin=\"checker\""), std::string::npos);
  EXPECT_NE(x.find("texrepeat=\"2 2\""), std::string::npos);
  EXPECT_NE(x.find("<geom name=\"floor\" type=\"plane\""), std::string::npos);
  EXPECT_NE(x.find("friction=\"0.75 0.005 0.0001\""), std::string::npos);
  // The mark: a mocap body at its place, a thin visual-only disc of its radius.
  EXPECT_NE(x.find("<body name=\"mark_red\" mocap=\"true\" pos=\"0.125 -0.5 0\""),
            std::string::npos);
  EXPECT_NE(x.find("<geom type=\"cylinder\" size=\"0.25 0.0005"), std::string::npos) << x;
  // A glare blob gets its emissive material.
  EXPECT_NE(x.find("<material name=\"glare_spot\" emission=\"0.9\""), std::string::npos);
}

// A ball or a box on the floor is a loose object (a free body the robot pushes aside), a glare
// spot is not solid at all: checked in the compiled model, then by physics — a box pressed into
// a standing paw moves, the paw does not.
TEST(Mjcf, BallsAndBoxesAreLooseBodiesTheRobotPushesAside) {
  World w = small_world();
  Distractor ball, box;
  ball.name = "ball";
  ball.kind = DistractorKind::ball;
  ball.size_m = 0.04;
  ball.position_m = {0.6, 0.3};
  box.name = "box";
  box.kind = DistractorKind::box;
  box.size_m = 0.04;
  w.distractors.push_back(ball);
  w.distractors.push_back(box);
  SimOptions o;
  o.camera_rate_hz = 0.0;  // physics only
  Simulator sim(robot(), w, o);
  const mjModel_* m = sim.mj_model();
  for (const char* name : {"ball_body", "box_body"}) {
    const int b = body_named(m, name);
    ASSERT_GE(b, 0) << name;
    ASSERT_EQ(m->body_jntnum[b], 1) << name;
    EXPECT_EQ(m->jnt_type[m->body_jntadr[b]], mjJNT_FREE) << name;
    EXPECT_NEAR(m->body_mass[b], 0.05, 1e-9) << name;
  }
  EXPECT_LT(body_named(m, "spot_body"), 0);
  // The box put 5 mm into the standing robot's LF paw, from the front: the contact pushes the
  // box out, the paw stays where it stands (a fixed box would push the paw instead).
  sim.reset();
  for (int i = 0; i < 50; ++i) sim.step();  // settle
  mjData_* d = sim.mj_data();
  const Eigen::Vector3d paw = sim.paw_truth()[static_cast<std::size_t>(Leg::LF)].ball_centre_m;
  const int bx = body_named(m, "box_body");
  const int q = m->jnt_qposadr[m->body_jntadr[bx]];
  const double ball_r = robot()->ball_radius_m();
  const double box_x = paw.x() + ball_r + 0.02 - 0.005;  // box half size 0.02
  d->qpos[q] = box_x;
  d->qpos[q + 1] = paw.y();
  d->qpos[q + 2] = 0.02;
  for (int i = 0; i < 100; ++i) sim.step();
  const Eigen::Vector3d paw_after =
      sim.paw_truth()[static_cast<std::size_t>(Leg::LF)].ball_centre_m;
  EXPECT_GT(d->xpos[3 * bx] - box_x, 0.003) << "the box did not move";
  EXPECT_LT((paw_after - paw).head<2>().norm(), 0.001) << "the paw was pushed";
  EXPECT_NEAR(d->xpos[3 * bx + 2], 0.02, 0.003);  // still on the floor
}

TEST(Mjcf, EveryLegJointIsAHingeWithAPositionServo) {
  SimOptions o;
  o.kp_nm_per_rad = 12.5;
  o.third_width_px = 640;
  o.third_height_px = 10;  // smaller than the head camera: the buffer keeps the camera's height
  const auto model = robot();
  const std::string x =
      build_mjcf(*model, World{}, o, Eigen::Vector3d(0, 0, 0.2), Eigen::Quaterniond::Identity());
  for (const LegSpec& leg : model->description().legs) {
    for (const JointSpec& j : leg.joints) {
      const std::string name(joint_name(j.id));
      EXPECT_EQ(count(x, "<joint name=\"" + name + "\" type=\"hinge\""), 1) << name;
      EXPECT_EQ(count(x, "<position name=\"" + name + "\" joint=\"" + name + "\" kp=\"12.5\""), 1)
          << name;
    }
  }
  EXPECT_NE(
      x.find("offwidth=\"640\" offheight=\"" + std::to_string(model->camera().height_px) + "\""),
      std::string::npos);
  EXPECT_EQ(count(x, "mocap=\"true\""), 0);  // no marks in an empty world
}

}  // namespace
}  // namespace pawprint::sim
