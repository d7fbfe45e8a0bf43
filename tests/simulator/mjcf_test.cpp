// SPDX-License-Identifier: Apache-2.0
// The MJCF builder is plain text work (pawprint/sim/mjcf.hpp): these check the generated XML of a
// small world without compiling it in MuJoCo.
#include <gtest/gtest.h>

#include <string>

#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/sim/mjcf.hpp"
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
