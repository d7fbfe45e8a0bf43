// SPDX-License-Identifier: Apache-2.0
// The reach zone (plugins/skills/support/include/pawprint/skills/reach_zone.hpp) against
// independent truth: the model's forward kinematics of the checked path's joint angles, the
// balance computation after the shift, the pinhole projection written out here, and the robot's
// shapes (body_shapes.hpp). And `pawprint reach-zone` run as a user would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/locate_mark/locate_core.hpp"  // plugins/skills/locate_mark
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/reach_zone.hpp"
#include "pawprint/skills/stance_search.hpp"
#include "reach_stages.hpp"
#include "robot_fixture.hpp"
#include "tool_run.hpp"

namespace pawprint {
namespace {

std::shared_ptr<const RobotModel> model() { return test::ers7(); }
using FrontSolvers = test::ReachStages;  // both front legs

const FrontSolvers& stages() {
  static const FrontSolvers s;
  return s;
}

JointVector crouch() { return model()->posture("reach_crouch"); }

/// The zone of reach_crouch at 5 mm cells, computed once for the tests that read it.
const skills::ReachZone& crouch_zone() {
  static const skills::ReachZone z = [] {
    skills::ReachZoneOptions o;
    o.cell_m = 0.005;
    o.extent_m = 0.09;
    return skills::compute_reach_zone(*model(), crouch(), skills::solvers_of(stages()), o);
  }();
  return z;
}

TEST(ReachZone, SolversOfFindsTheInstancePerLeg) {
  const skills::SolverLookup find = skills::solvers_of(stages());
  ASSERT_NE(find(Leg::LF), nullptr);
  ASSERT_NE(find(Leg::RF), nullptr);
  EXPECT_EQ(find(Leg::LF)->leg(), Leg::LF);
  EXPECT_EQ(find(Leg::RF)->leg(), Leg::RF);
  EXPECT_EQ(find(Leg::LH), nullptr);
}

// Every sampled reachable cell: the path's joint angles, put through the model's forward
// kinematics, put the contact point on the target (moved by −shift, as the shift moves the body)
// within 1 mm in the floor plane and press_m below it; every waypoint's angles reproduce the
// waypoint and lie inside the joint limits; the shift leaves the COM the margin inside the other
// three feet (compute_balance).
TEST(ReachZone, ReachableCellsReallyReachByForwardKinematics) {
  const skills::ReachZone& zone = crouch_zone();
  const skills::ReachZoneOptions defaults;
  int checked = 0;
  for (const skills::PawZone& z : zone.paws) {
    EXPECT_GT(z.reachable_cm2, 0.0) << leg_name(z.leg);
    const LiftShift& shift = z.balance;
    ASSERT_TRUE(shift.ok()) << shift.reason;
    EXPECT_GE(compute_balance(*model(), shift.joints_after, z.leg).margin_m,
              defaults.margin_m - 1e-4);
    int seen = 0;
    for (int iy = 0; iy < z.ny; ++iy) {
      for (int ix = 0; ix < z.nx; ++ix) {
        if ((z.cells[static_cast<std::size_t>(iy * z.nx + ix)] & skills::kReachable) == 0) {
          continue;
        }
        if (seen++ % 7 != 0) continue;  // a sample spread over the zone
        const Eigen::Vector3d target = skills::floor_point(zone.floor, z.centre(ix, iy));
        // From the head pose locate_mark would decide from (the shift depends on it).
        const JointVector joints =
            skills::zone_decision_joints(*model(), crouch(), target, defaults);
        const skills::PawReach r =
            skills::check_paw_reach(*model(), *skills::solvers_of(stages())(z.leg), joints, z.leg,
                                    target, defaults.margin_m, defaults.path, false);
        ASSERT_TRUE(r.ok) << r.reason;
        ASSERT_EQ(r.path.angles_rad.size(), 3u);
        for (std::size_t w = 0; w < r.path.angles_rad.size(); ++w) {
          const LegAngles& q = r.path.angles_rad[w];
          for (int j = 0; j < 3; ++j) {
            EXPECT_TRUE(model()->limits(leg_joint(z.leg, j)).contains(q[j], 1e-9));
          }
          EXPECT_LT((model()->foot_point(z.leg, q, FootPoint::ball_centre) - r.path.waypoints_m[w])
                        .norm(),
                    1e-3);
        }
        EXPECT_GE(compute_balance(*model(), r.balance.joints_after, z.leg).margin_m,
                  defaults.margin_m - 1e-4);
        EXPECT_LE(r.balance.shift_m.norm(), shift.shift_m.norm() + 1e-12);  // z.balance: largest
        const Eigen::Vector3d n = r.balance.stance.floor.normal;
        const Eigen::Vector3d contact =
            model()->foot_point(z.leg, r.path.angles_rad.back(), FootPoint::ball_centre) -
            model()->ball_radius_m() * n;
        const Eigen::Vector3d off = contact - (target - r.balance.shift_m);
        EXPECT_LT((off - off.dot(n) * n).norm(), 1e-3) << ix << "," << iy;
        EXPECT_NEAR(off.dot(n), -defaults.path.press_m, 1e-3);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(ReachZone, AFarPointIsNeitherReachableNorUsable) {
  const skills::ReachZone& zone = crouch_zone();
  for (const skills::PawZone& z : zone.paws) {
    const Eigen::Vector2d far = z.contact_m + Eigen::Vector2d(0.4, 0.0);
    EXPECT_EQ(z.at(far) & skills::kReachable, 0);
    EXPECT_FALSE(zone.usable(far));
    const skills::PawReach r =
        skills::check_paw_reach(*model(), *skills::solvers_of(stages())(z.leg), crouch(), z.leg,
                                skills::floor_point(zone.floor, far), 0.015, {}, false);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("cannot reach"), std::string::npos) << r.reason;
  }
}

TEST(ReachZone, AreasAreTheCellCountsTimesTheCellArea) {
  const skills::ReachZone& zone = crouch_zone();
  for (const skills::PawZone& z : zone.paws) {
    int reach = 0, vis = 0, use = 0;
    for (const std::uint8_t f : z.cells) {
      reach += (f & skills::kReachable) != 0;
      vis += (f & skills::kVisible) != 0;
      use += (f & skills::kUsable) == skills::kUsable;
    }
    const double cell_cm2 = z.cell_m * z.cell_m * 1e4;
    EXPECT_NEAR(z.reachable_cm2, reach * cell_cm2, 1e-9);
    EXPECT_NEAR(z.visible_cm2, vis * cell_cm2, 1e-9);
    EXPECT_NEAR(z.usable_cm2, use * cell_cm2, 1e-9);
    EXPECT_GT(z.usable_cm2, 0.0);
    // The grid is centred on the paw's contact.
    EXPECT_LT((z.centre(z.nx / 2, z.ny / 2) - z.contact_m).norm(), 1e-12);
  }
}

// A small window at the paw (the paw can always be put back down where it stands, and a little
// around it): every cell is reachable, so the area is nx·ny·cell².
TEST(ReachZone, AnAllReachableGridHasTheWholeArea) {
  skills::ReachZoneOptions o;
  o.cell_m = 0.002;
  o.extent_m = 0.004;
  o.reach_margin_m = 0.0;  // the margin would drop the border cells (their neighbours are off-grid)
  const skills::ReachZone zone =
      skills::compute_reach_zone(*model(), crouch(), skills::solvers_of(stages()), o);
  for (const skills::PawZone& z : zone.paws) {
    ASSERT_EQ(z.nx, 5);
    ASSERT_EQ(z.ny, 5);
    for (const std::uint8_t f : z.cells) ASSERT_NE(f & skills::kReachable, 0);
    EXPECT_NEAR(z.reachable_cm2, z.nx * z.ny * o.cell_m * o.cell_m * 1e4, 1e-9);
  }
}

// The reach margin: with a margin of one cell, a cell is reachable exactly when it and its four
// neighbours (the cell centres within the margin; the diagonals are farther) are reachable
// without a margin, cells at the grid's border never (their neighbours are off the grid). The
// erosion is written out here on the margin-free zone.
TEST(ReachZone, TheReachMarginKeepsACellOnlyIfTheCellsAroundItAreReachedToo) {
  skills::ReachZoneOptions o;
  o.cell_m = 0.005;
  o.extent_m = 0.09;
  o.reach_margin_m = 0.0;
  o.visibility_everywhere = false;
  const skills::ReachZone raw =
      skills::compute_reach_zone(*model(), crouch(), skills::solvers_of(stages()), o);
  o.reach_margin_m = 0.005;
  const skills::ReachZone kept =
      skills::compute_reach_zone(*model(), crouch(), skills::solvers_of(stages()), o);
  for (std::size_t k = 0; k < 2; ++k) {
    const skills::PawZone& a = raw.paws[k];
    const skills::PawZone& b = kept.paws[k];
    ASSERT_EQ(a.nx, b.nx);
    const auto reached = [&](int ix, int iy) {
      return ix >= 0 && iy >= 0 && ix < a.nx && iy < a.ny &&
             (a.cells[static_cast<std::size_t>(iy * a.nx + ix)] & skills::kReachable) != 0;
    };
    int eroded = 0;
    for (int iy = 0; iy < a.ny; ++iy) {
      for (int ix = 0; ix < a.nx; ++ix) {
        const bool expect = reached(ix, iy) && reached(ix - 1, iy) && reached(ix + 1, iy) &&
                            reached(ix, iy - 1) && reached(ix, iy + 1);
        const bool got =
            (b.cells[static_cast<std::size_t>(iy * b.nx + ix)] & skills::kReachable) != 0;
        ASSERT_EQ(got, expect) << leg_name(b.leg) << " cell " << ix << "," << iy;
        eroded += reached(ix, iy) && !got;
      }
    }
    EXPECT_GT(eroded, 0) << leg_name(b.leg);
    EXPECT_GT(b.reachable_cm2, 0.0);
    EXPECT_LT(b.reachable_cm2, a.reachable_cm2);
  }
  o.reach_margin_m = -0.001;
  EXPECT_THROW(skills::compute_reach_zone(*model(), crouch(), skills::solvers_of(stages()), o),
               std::invalid_argument);
}

// From one given head pose: every visible cell's mark disc (64 points on its outline, denser
// than the zone samples, and its centre) projects inside the image by the pinhole model written
// out here, and no robot shape is on the line from the camera (the shapes posed at the posture).
TEST(ReachZone, AVisibleCellsMarkProjectsInsideTheImageAndIsNotBlocked) {
  skills::ReachZoneOptions o;
  o.cell_m = 0.01;
  o.extent_m = 0.25;
  // Aimed 13-25 cm ahead of the LF paw: a view with room for whole marks.
  const HeadAngles head{-0.6, 0.3, 0.0};
  o.head_poses = {head};
  const skills::ReachZone zone =
      skills::compute_reach_zone(*model(), crouch(), skills::solvers_of(stages()), o);
  const CameraPose cam = model()->camera_pose(head);
  const PinholeIntrinsics k = model()->camera().intrinsics();
  const std::vector<PosedShape> shapes = pose_shapes(*model(), crouch(), head);
  const double radius = 0.5 * std::sqrt(2.0) * o.mark_size_m;
  int visible = 0;
  for (const skills::PawZone& z : zone.paws) {
    for (int iy = 0; iy < z.ny; ++iy) {
      for (int ix = 0; ix < z.nx; ++ix) {
        if ((z.cells[static_cast<std::size_t>(iy * z.nx + ix)] & skills::kVisible) == 0) continue;
        ++visible;
        for (int s = 0; s <= 64; ++s) {
          const double a = 2.0 * 3.14159265358979323846 * s / 64.0;
          const Eigen::Vector2d d =
              s == 64 ? Eigen::Vector2d::Zero()
                      : Eigen::Vector2d(radius * std::cos(a), radius * std::sin(a));
          const Eigen::Vector3d p = skills::floor_point(zone.floor, z.centre(ix, iy) + d);
          // Camera frame: x right, y down, z along the optical axis (the pose's columns).
          const Eigen::Vector3d q(cam.axes.col(0).dot(p - cam.position_m),
                                  cam.axes.col(1).dot(p - cam.position_m),
                                  cam.axes.col(2).dot(p - cam.position_m));
          ASSERT_GT(q.z(), 0.0);
          const double u = k.cx_px + k.fx_px * q.x() / q.z();
          const double v = k.cy_px + k.fy_px * q.y() / q.z();
          EXPECT_GE(u, 0.0);
          EXPECT_GE(v, 0.0);
          EXPECT_LE(u, k.width_px);
          EXPECT_LE(v, k.height_px);
          EXPECT_FALSE(segment_blocked(shapes, cam.position_m, p));
        }
      }
    }
  }
  EXPECT_GT(visible, 0);
  // A cell this pose cannot see: beside the RF paw, outboard (it looks ahead and left).
  EXPECT_EQ(
      zone.paws[1].at(zone.paws[1].contact_m + Eigen::Vector2d(0.0, -0.07)) & skills::kVisible, 0);
}

TEST(ReachZone, BadPosturesAreClearErrors) {
  const auto solvers = skills::solvers_of(stages());
  JointVector q = crouch();
  q[static_cast<std::size_t>(JointId::lf_j3)] = 2.5;  // past the knee's 122°
  try {
    skills::compute_reach_zone(*model(), q, solvers, {});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lf_j3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the joint limits"), std::string::npos);
  }
  q = crouch();
  q[static_cast<std::size_t>(JointId::rh_j3)] += 0.15;  // the RH paw comes up off the floor
  try {
    skills::compute_reach_zone(*model(), q, solvers, {});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not on one plane"), std::string::npos) << e.what();
  }
}

TEST(ReachZone, ADescriptionWithoutShapesNamesTheMissingOnes) {
  RobotDescription d = model()->description();
  d.shapes.erase(std::remove_if(d.shapes.begin(), d.shapes.end(),
                                [](const LinkShape& s) { return s.name == "lf_shank"; }),
                 d.shapes.end());
  const RobotModel without(d);
  try {
    skills::compute_reach_zone(without, crouch(), skills::solvers_of(stages()), {});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lf_shank"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("rf_shank"), std::string::npos) << e.what();
  }
}

// locate_mark's decision is check_paw_reach's answer for the nearer paw.
TEST(ReachZone, DecidePawUsesCheckPawReach) {
  const skills::ReachZone& zone = crouch_zone();
  const skills::PawZone& lf = zone.paws[0];
  const Eigen::Vector3d target =
      skills::floor_point(zone.floor, lf.contact_m + Eigen::Vector2d(0.01, 0.0));
  const auto d = skills::decide_paw(*model(), stages(), crouch(), target, 0.015);
  const skills::PawReach r =
      skills::check_paw_reach(*model(), *skills::solvers_of(stages())(Leg::LF), crouch(), Leg::LF,
                              target, 0.015, {}, false, "left_front");
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_TRUE(d.leg) << d.reason;
  EXPECT_EQ(*d.leg, Leg::LF);
  EXPECT_EQ(d.reason, r.reason);
  EXPECT_EQ(lf.at(lf.contact_m + Eigen::Vector2d(0.01, 0.0)) & skills::kReachable,
            skills::kReachable);
}

// build_stance puts the four contacts on the requested floor points: independent check by the
// model's forward kinematics and the stance (height, pitch) it computes.
TEST(StanceSearch, BuildStancePutsTheFeetWhereAsked) {
  skills::StanceParams p;
  p.body_height_m = 0.10;
  p.pitch_rad = 0.2;
  p.front_x_m = 0.06;
  p.front_out_m = 0.01;
  p.hind_x_m = 0.03;
  std::string why;
  const auto q = skills::build_stance(*model(), p, crouch(), &why);
  ASSERT_TRUE(q) << why;
  const Stance s = compute_stance(*model(), *q);
  EXPECT_NEAR(s.body_height_m, p.body_height_m, 1e-6);
  EXPECT_NEAR(s.pitch_rad, p.pitch_rad, 1e-6);
  for (const Leg leg : kAllLegs) EXPECT_LT(s.clearance_m[static_cast<std::size_t>(leg)], 1e-6);
  const FloorFrame f = floor_frame(s.floor);
  const Eigen::Vector2d lh = f.to_2d(s.contact_m[static_cast<std::size_t>(Leg::LH)]);
  EXPECT_NEAR(lh.x(), -p.hind_x_m, 1e-6);
  const Eigen::Vector2d lf = f.to_2d(s.contact_m[static_cast<std::size_t>(Leg::LF)]);
  const Eigen::Vector2d j1 = f.to_2d(model()->leg(Leg::LF).joints[0].point_m);
  EXPECT_NEAR(lf.x() - j1.x(), p.front_x_m, 1e-6);
  EXPECT_NEAR(lf.y(), model()->leg(Leg::LF).ball_centre_m.y() + p.front_out_m, 1e-6);
}

// The search keeps only stances the robot can get into without dragging a foot: among eight
// around reach_stance (some taller and more nose-down, which the planted transition from the
// default posture cannot plan), it returns reach_stance's parameters and drops at least one;
// the plan of every kept stance, and the failure of every dropped one, is checked again here.
TEST(StanceSearch, StancesWithoutAPlantedTransitionAreDropped) {
  skills::StanceSearchOptions o;
  o.body_heights_m = {0.1125, 0.1175};
  o.pitches_rad = {0.25, 0.325};
  o.front_x_m = {0.025, 0.035};
  o.front_out_m = {0.0};
  o.hind_x_m = {0.015};
  o.fine_cell_m = 0.005;
  o.keep = 8;
  const JointVector from = model()->default_posture();
  const skills::StanceSearch all =
      skills::search_stances(*model(), skills::solvers_of(stages()), o, crouch());
  o.transition_from = from;
  const skills::StanceSearch s =
      skills::search_stances(*model(), skills::solvers_of(stages()), o, crouch());
  EXPECT_EQ(all.no_transition, 0u);
  EXPECT_GT(s.no_transition, 0u);
  EXPECT_EQ(s.best.size() + s.no_transition, all.best.size());
  bool found_reach_stance = false;
  for (const skills::StanceResult& r : s.best) {
    EXPECT_GE(r.transition_stages, 1);
    EXPECT_TRUE(skills::plan_posture_transition(*model(), from, r.joints).ok());
    found_reach_stance = found_reach_stance || (std::fabs(r.params.body_height_m - 0.1125) < 1e-9 &&
                                                std::fabs(r.params.pitch_rad - 0.25) < 1e-9 &&
                                                std::fabs(r.params.front_x_m - 0.035) < 1e-9);
  }
  EXPECT_TRUE(found_reach_stance);
  // Every stance the unchecked search returned and the checked one dropped has no plan.
  const auto same = [](const skills::StanceParams& a, const skills::StanceParams& b) {
    return std::fabs(a.body_height_m - b.body_height_m) < 1e-9 &&
           std::fabs(a.pitch_rad - b.pitch_rad) < 1e-9 &&
           std::fabs(a.front_x_m - b.front_x_m) < 1e-9;
  };
  for (const skills::StanceResult& r : all.best) {
    const bool kept = std::any_of(s.best.begin(), s.best.end(), [&](const skills::StanceResult& k) {
      return same(k.params, r.params);
    });
    if (!kept) {
      EXPECT_FALSE(skills::plan_posture_transition(*model(), from, r.joints).ok());
    }
  }
}

// `pawprint reach-zone`, run as a user would.
std::string temp_config() {
  const std::string file = testing::TempDir() + "reach_zone_test.yaml";
  std::ofstream(file) << "schema_version: 1\nrobot:\n  description: " << PAWPRINT_SOURCE_DIR
                      << "/configs/robots/ers7.yaml\npipeline:\n  reach:\n"
                         "    left_front: { plugin: ers7_leg_ik, params: { leg: LF } }\n"
                         "    right_front: { plugin: ers7_leg_ik, params: { leg: RF } }\n"
                         "behavior:\n  plugin: state_machine\n  params:\n    definition: "
                      << PAWPRINT_SOURCE_DIR << "/behaviors/reach_mark.yaml\n";
  return file;
}

TEST(ReachZoneCli, JsonGridsAreTheAreasAndThePostureIsTheBehavioursOwn) {
  const std::string png = testing::TempDir() + "reach_zone_test.png";
  std::remove(png.c_str());
  const test::ToolRun r =
      test::run_tool("reach-zone --config " + temp_config() + " --cell-mm 5 --json --png " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["posture"], "reach_stance");  // behaviors/reach_mark.yaml's initialise state
  ASSERT_EQ(j["paws"].size(), 2u);
  for (const auto& p : j["paws"]) {
    const double cell = p["grid"]["cell_m"].get<double>();
    int cells = 0;
    for (const auto& run : p["grid"]["usable"]) cells += run[2].get<int>() - run[1].get<int>() + 1;
    EXPECT_NEAR(p["usable_cm2"].get<double>(), cells * cell * cell * 1e4, 1e-9);
    EXPECT_GE(p["reachable_cm2"].get<double>(), p["usable_cm2"].get<double>());
    EXPECT_GT(p["usable_cm2"].get<double>(), 0.0);
    // The usable extent contains the centres of the usable runs.
    const auto& first = p["grid"]["usable"][0];
    const double x = p["grid"]["origin_m"][0].get<double>() + cell * first[1].get<int>();
    EXPECT_GE(x, p["usable_extent_m"]["x"][0].get<double>() - 1e-9);
    EXPECT_LE(x, p["usable_extent_m"]["x"][1].get<double>() + 1e-9);
  }
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(ReachZoneCli, BadInputExitsTwoWithTheReason) {
  const test::ToolRun unknown = test::run_tool(
      "reach-zone --config " + temp_config() + " --posture nope", test::Stderr::capture);
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("reach_crouch"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("webots_default"), std::string::npos) << unknown.err;
  const test::ToolRun missing =
      test::run_tool("reach-zone --config /nonexistent.yaml", test::Stderr::capture);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent.yaml"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace pawprint
