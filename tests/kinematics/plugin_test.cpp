// SPDX-License-Identifier: Apache-2.0
// The ers7_leg_ik reach plugin: registered, configured from the robot description, same answers
// as the library, clear error without a description.
#include <gtest/gtest.h>

#include "kin_test_support.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint {
namespace {

ParamSet params_from(const std::string& yaml, Diagnostics& d) {
  auto node = load_yaml_text(yaml, "test.yaml", d);
  EXPECT_TRUE(node.has_value());
  const PluginInfo* info = Registry::instance().find("reach", "ers7_leg_ik");
  EXPECT_NE(info, nullptr);
  return validate_params(*node, info->schema(), "reach plugin 'ers7_leg_ik'");
}

TEST(Ers7LegIkPlugin, SolvesLikeTheLibrary) {
  const auto m = test::ers7();
  Diagnostics d;
  const ParamSet p = params_from("leg: RH", d);
  ASSERT_FALSE(d.has_errors()) << d.to_string();
  auto solver = Registry::instance().create<LegSolver>("ers7_leg_ik");
  ASSERT_NE(solver, nullptr);
  PluginContext ctx;
  ctx.instance = "pipeline.reach.right_hind";
  ctx.plugin = "ers7_leg_ik";
  ctx.robot = m;
  solver->configure(p, ctx);
  EXPECT_EQ(solver->leg(), Leg::RH);
  const LegAngles q(-0.4, 0.3, 1.1);
  const Eigen::Vector3d target = m->foot_point(Leg::RH, q, FootPoint::contact);
  EXPECT_LT((solver->forward(q, FootPoint::contact) - target).norm(), 1e-15);
  const IkResult r = solver->solve(target, FootPoint::contact, q);
  ASSERT_TRUE(r.ok());
  EXPECT_LT((r.angles_rad - q).norm(), 1e-9);
  const IkResult far = solver->solve(Eigen::Vector3d(1, 1, 1), FootPoint::contact, q);
  EXPECT_EQ(far.status, IkStatus::out_of_reach);
}

TEST(Ers7LegIkPlugin, NeedsARobotDescriptionAndALeg) {
  Diagnostics d;
  const ParamSet p = params_from("leg: LF", d);
  auto solver = Registry::instance().create<LegSolver>("ers7_leg_ik");
  ASSERT_NE(solver, nullptr);
  PluginContext ctx;
  ctx.instance = "pipeline.reach.left_front";
  try {
    solver->configure(p, ctx);
    FAIL() << "configure without a robot description must throw";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("robot"), std::string::npos) << e.what();
  }
  Diagnostics missing;
  params_from("{}", missing);
  EXPECT_TRUE(missing.has_errors());
  EXPECT_NE(missing.to_string().find("leg"), std::string::npos) << missing.to_string();
  Diagnostics wrong;
  params_from("leg: LX", wrong);
  EXPECT_TRUE(wrong.has_errors());
}

}  // namespace
}  // namespace pawprint
