// SPDX-License-Identifier: Apache-2.0
// The kinematics subcommands of the `pawprint` tool, run as a user would (JSON output, exit codes).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "kin_test_support.hpp"
#include "tool_run.hpp"

namespace pawprint {
namespace {

using test::run_tool;
using test::ToolRun;

Eigen::Vector3d vec(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

TEST(Cli, FkIkRoundTrip) {
  const ToolRun fk = run_tool("fk --leg RF 0.2 0.1 0.7 --json");
  ASSERT_EQ(fk.code, 0) << fk.out;
  const auto f = nlohmann::json::parse(fk.out);
  const Eigen::Vector3d contact = vec(f["contact_m"]);
  const auto m = test::ers7();
  EXPECT_LT((contact - m->foot_point(Leg::RF, LegAngles(0.2, 0.1, 0.7), FootPoint::contact)).norm(),
            1e-12);
  char args[256];
  std::snprintf(args, sizeof args,
                "ik --leg RF %.17g %.17g %.17g --point contact --seed 0.2 0.1 0.7 --json",
                contact.x(), contact.y(), contact.z());
  const ToolRun ik = run_tool(args);
  ASSERT_EQ(ik.code, 0) << ik.out;
  const auto i = nlohmann::json::parse(ik.out);
  EXPECT_EQ(i["status"], "ok");
  EXPECT_LT((vec(i["joints_rad"]) - Eigen::Vector3d(0.2, 0.1, 0.7)).norm(), 1e-9);
  EXPECT_LT(i["residual_m"].get<double>(), 1e-9);
  const ToolRun far = run_tool("ik --leg LF 0.5 0.5 0.5 --json");
  EXPECT_EQ(far.code, 1);
  EXPECT_EQ(nlohmann::json::parse(far.out)["status"], "out_of_reach");
}

TEST(Cli, CameraPoseAndBalance) {
  const ToolRun cam = run_tool("camera-pose 0 0 0 --json");
  ASSERT_EQ(cam.code, 0) << cam.out;
  const auto c = nlohmann::json::parse(cam.out);
  EXPECT_LT((vec(c["position_m"]) - test::mm(148.56, 0, 84.90)).norm(), 0.006 * test::kMm);
  EXPECT_LT((vec(c["optical_axis"]) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  const ToolRun bal = run_tool("balance --lift LF --margin-m 0.015 --json");
  ASSERT_EQ(bal.code, 0) << bal.out;
  const auto b = nlohmann::json::parse(bal.out);
  EXPECT_EQ(b["status"], "ok");
  EXPECT_LT(b["margin_before_m"].get<double>(), 0.0);
  EXPECT_GE(b["margin_after_m"].get<double>(), 0.015);
  EXPECT_TRUE(b["feet_after"]["LF"]["lifted"].get<bool>());
  const ToolRun bad = run_tool("balance --lift LF --margin-m 0.19");
  EXPECT_EQ(bad.code, 1);
  EXPECT_EQ(run_tool("fk --leg XX 0 0 0").code, 2);
  EXPECT_EQ(run_tool("fk --robot /nonexistent.yaml 0 0 0").code, 2);
}

}  // namespace
}  // namespace pawprint
