// SPDX-License-Identifier: Apache-2.0
// The mujoco_sim backend against independent expectations: the kinematics library (paw and
// camera poses), the pinhole model (where a mark appears), and physics outcomes (stands, tips
// over without a weight shift, stays up with one). Headless: OSMesa needs no display.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "configured_plugin.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/detector.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/balance.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/polygon.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/mujoco_sim/mujoco_sim.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/runtime/scheduler.hpp"
#include "pawprint/sim/simulator.hpp"
#include "pawprint/vision/color.hpp"
#include "robot_fixture.hpp"

namespace pawprint::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const RobotModel> robot() { return test::ers7(); }

SimOptions physics_only() {
  SimOptions o;
  o.camera_rate_hz = 0.0;
  return o;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

TEST(WorldFiles, RepositoryWorldsAreValid) {
  const std::filesystem::path dir = std::filesystem::path(PAWPRINT_SOURCE_DIR) / "configs/worlds";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    Diagnostics d;
    const auto w = load_world(entry.path(), d);
    EXPECT_TRUE(w.has_value()) << entry.path() << "\n" << d.to_string();
    if (w) {
      Simulator sim(robot(), *w, physics_only());  // the generated model compiles
      EXPECT_GT(sim.mjcf().size(), 1000u);
    }
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(WorldFiles, ErrorsHaveFileLineColumnAndUnknownKeysFail) {
  const std::string text =
      "schema_version: 1\n"
      "floor: {kind: lava}\n"
      "marks:\n"
      "  - {shape: square, size_m: 0.04, position_m: [0.2, 0], colr: [255, 0, 0]}\n"
      "  - {shape: hexagon, position_m: [0.2]}\n";
  Diagnostics d;
  EXPECT_FALSE(load_world_text(text, "bad.yaml", d).has_value());
  const std::string s = d.to_string();
  EXPECT_NE(s.find("bad.yaml:2:"), std::string::npos) << s;
  EXPECT_NE(s.find("lava"), std::string::npos) << s;
  EXPECT_NE(s.find("bad.yaml:4:"), std::string::npos) << s;
  EXPECT_NE(s.find("colr"), std::string::npos) << s;
  EXPECT_NE(s.find("hexagon"), std::string::npos) << s;
  EXPECT_GE(d.error_count(), 4u) << s;
}

// The simulated bodies must sit exactly where the kinematics library puts them.
TEST(Model, PawAndCameraPosesEqualKinematics) {
  Simulator sim(robot(), default_world(), physics_only());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_pos = 0.0, worst_cam = 0.0, worst_axes = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const JointLimits& l = robot()->limits(static_cast<JointId>(i));
      q[i] = l.min_rad + unit(rng) * (l.max_rad - l.min_rad);
    }
    Pose body;  // an arbitrary trunk pose, so the body↔world transform is exercised too
    body.position_m = {unit(rng) - 0.5, unit(rng) - 0.5, 0.3 + unit(rng)};
    body.rotation = (Eigen::AngleAxisd(2 * kPi * unit(rng), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(unit(rng) - 0.5, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(unit(rng) - 0.5, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    sim.set_state(body, q);
    for (Leg leg : kAllLegs) {
      const Eigen::Vector3d expected = robot()->leg_points(leg, leg_angles(q, leg)).ball_centre_m;
      worst_pos = std::max(worst_pos, (sim.ball_centre_in_body(leg) - expected).norm());
    }
    const CameraPose expected = robot()->camera_pose(head_angles(q));
    const CameraPose got = sim.camera_in_body();
    worst_cam = std::max(worst_cam, (got.position_m - expected.position_m).norm());
    worst_axes = std::max(worst_axes, angle_between(got.axes, expected.axes));
  }
  EXPECT_LT(worst_pos, 1e-4);
  EXPECT_LT(worst_cam, 1e-4);
  EXPECT_LT(worst_axes * 180.0 / kPi, 0.05);
  char text[96];
  std::snprintf(text, sizeof text, "paw %.3g m, camera %.3g m, axes %.3g deg", worst_pos, worst_cam,
                worst_axes * 180.0 / kPi);
  RecordProperty("worst_errors", text);
}

TEST(Backend, WriteClampsAndReportsAndNeverExceedsLimits) {
  auto backend = Registry::instance().create<RobotBackend>("mujoco_sim");
  ASSERT_NE(backend, nullptr);
  ParamSchema schema = mujoco_sim::MujocoSim::schema();
  ParamSet params = default_params(schema);
  params.set("camera_rate_hz", 0.0, true);
  PluginContext ctx;
  ctx.robot = robot();
  backend->configure(params, ctx);
  backend->activate();
  const JointLimits knee = robot()->limits(JointId::lf_j3);
  const JointLimits pan = robot()->limits(JointId::head_pan);
  JointCommand cmd;
  cmd.target_rad[index_of(JointId::lf_j3)] = knee.max_rad + 1.0;
  cmd.target_rad[index_of(JointId::head_pan)] = std::nan("");
  cmd.target_rad[index_of(JointId::rf_j3)] = 0.5 * (knee.min_rad + knee.max_rad);  // inside
  const WriteReport report = backend->write(cmd);
  ASSERT_EQ(report.clamped.size(), 2u);
  EXPECT_EQ(report.clamped[0], JointId::head_pan);
  EXPECT_EQ(report.clamped[1], JointId::lf_j3);
  auto& sim = dynamic_cast<mujoco_sim::MujocoSim&>(*backend).simulator();
  EXPECT_DOUBLE_EQ(sim.targets()[index_of(JointId::lf_j3)], knee.max_rad);
  EXPECT_TRUE(pan.contains(sim.targets()[index_of(JointId::head_pan)]));
  // The servo moves at most its max speed; after 1 s the knee is at its (clamped) target.
  backend->advance_to(0.1);
  const double start = robot()->default_posture()[index_of(JointId::lf_j3)];
  const double moved = backend->read().joint_rad[index_of(JointId::lf_j3)] - start;
  EXPECT_LT(moved, robot()->max_speed_rad_s(JointId::lf_j3) * 0.1 + 0.01);
  backend->advance_to(1.0);
  const SensorSnapshot s = backend->read();
  EXPECT_NEAR(s.time_s, 1.0, 1e-9);
  EXPECT_NEAR(s.joint_rad[index_of(JointId::lf_j3)], knee.max_rad, 0.03);
  for (std::size_t i = 0; i < kJointCount; ++i)
    EXPECT_TRUE(robot()->limits(static_cast<JointId>(i)).contains(s.joint_rad[i], 0.01))
        << joint_name(static_cast<JointId>(i));
  backend->deactivate();
}

// Project a mark's corners with the kinematic camera pose and the pinhole model, rasterise the
// polygon at pixel centres, and compare with the red pixels MuJoCo rendered.
TEST(Camera, MarkAppearsAtPinholePredictedPixel) {
  World world = default_world();
  Mark mark;
  mark.name = "target";
  mark.size_m = 0.05;
  mark.colour = {0.9, 0.05, 0.05};
  world.marks.push_back(mark);
  Simulator sim(robot(), world, physics_only());

  JointVector q = robot()->default_posture();
  set_head_angles(q, HeadAngles{-0.55, 0.25, 0.1});
  Pose body;
  body.position_m = {0.1, -0.05, 0.16};
  body.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sim.set_state(body, q);

  const PinholeIntrinsics& k = robot()->camera().intrinsics();
  const CameraPose cam_b = robot()->camera_pose(head_angles(q));
  const Eigen::Vector3d cam_w = body.rotation * cam_b.position_m + body.position_m;
  const Eigen::Matrix3d axes_w = body.rotation * cam_b.axes;
  // Put the mark where the ray through a chosen pixel meets the floor, off-centre on purpose.
  // PinholeIntrinsics (kinematics, after the merge) uses image.hpp's convention: pixel centres at
  // integers, so projections compare with pixel indices directly.
  const Eigen::Vector2d aim_px(130.0, 95.0);
  const Eigen::Vector3d ray_w = axes_w * pixel_ray(k, aim_px);
  ASSERT_LT(ray_w.z(), 0.0);
  const double top = sim.mark("target").top_z_m;
  const Eigen::Vector3d hit = cam_w + ray_w * ((top - cam_w.z()) / ray_w.z());
  const double yaw = 0.4;
  sim.place_mark("target", hit.head<2>(), yaw);
  EXPECT_NEAR((sim.mark("target").position_m - hit.head<2>()).norm(), 0.0, 1e-12);

  // The mark is a thin box: its silhouette is the convex hull of its 8 projected corners (the
  // near side face shows as a sliver below the top face).
  std::vector<Eigen::Vector2d> corners;
  for (double z : {0.0, top})
    for (const auto& c : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1), Eigen::Vector2d(-1, -1),
                          Eigen::Vector2d(1, -1)}) {
      const Eigen::Vector2d off = Eigen::Rotation2Dd(yaw) * (0.5 * mark.size_m * c);
      const Eigen::Vector3d p(hit.x() + off.x(), hit.y() + off.y(), z);
      const auto px = project(k, axes_w.transpose() * (p - cam_w));
      ASSERT_TRUE(px.has_value());
      corners.push_back(*px);
    }
  const std::vector<Eigen::Vector2d> poly = convex_hull(corners);
  ASSERT_GE(poly.size(), 4u);
  auto inside = [&](double u, double v) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      if ((poly[i].y() > v) != (poly[j].y() > v) &&
          u < (poly[j].x() - poly[i].x()) * (v - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                  poly[i].x())
        in = !in;
    }
    return in;
  };

  const Image img = sim.render_head();
  ASSERT_EQ(img.width, k.width_px);
  ASSERT_EQ(img.height, k.height_px);
  long nonzero = 0;
  Eigen::Vector2d sum_red = Eigen::Vector2d::Zero(), sum_exp = Eigen::Vector2d::Zero();
  long n_red = 0, n_exp = 0, disagree = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const std::uint8_t* p = img.row(v) + 3 * u;
      nonzero += (p[0] | p[1] | p[2]) != 0;
      const bool red = p[0] > 60 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
      const bool exp = inside(u, v);
      if (red) sum_red += Eigen::Vector2d(u, v), ++n_red;
      if (exp) sum_exp += Eigen::Vector2d(u, v), ++n_exp;
      disagree += red != exp;
    }
  EXPECT_GT(nonzero, img.width * img.height * 9 / 10) << "image (nearly) all zero";
  ASSERT_GT(n_exp, 50);
  ASSERT_GT(n_red, 50);
  const Eigen::Vector2d c_red = sum_red / n_red, c_exp = sum_exp / n_exp;
  RecordProperty("centroid_error_px", std::to_string((c_red - c_exp).norm()));
  // Target < 1 px (docs/background.md §10); measured ≈ 0.04 px, so hold it to 0.25 px: a half-pixel
  // convention slip (corner vs centre origin) would show as 0.5 px.
  EXPECT_LT((c_red - c_exp).norm(), 0.25)
      << "rendered " << c_red.transpose() << " predicted " << c_exp.transpose();
  // Only edge pixels may disagree.
  EXPECT_LT(disagree, static_cast<long>(4 * std::sqrt(static_cast<double>(n_exp)) * 2));
}

TEST(Camera, FramesAt30HzCarryHeadAngles) {
  SimOptions o;
  o.camera_rate_hz = 30.0;
  Simulator sim(robot(), default_world(), o);
  int frames = 0;
  double last_t = -1.0;
  for (int tick = 1; tick <= 100; ++tick) {  // 0.2 s at 2 ms
    sim.advance_to(tick * 0.002);
    if (auto f = sim.take_frame()) {
      ++frames;
      EXPECT_EQ(f->image.format, PixelFormat::rgb8);
      EXPECT_EQ(f->sequence, static_cast<std::uint64_t>(frames - 1));
      if (last_t >= 0.0) {
        EXPECT_NEAR(f->timestamp_s - last_t, 1.0 / 30.0, 0.0021);
      }
      last_t = f->timestamp_s;
      const HeadAngles h = head_angles(sim.measured_joints());
      EXPECT_DOUBLE_EQ(f->head.tilt_rad, h.tilt_rad);
      EXPECT_DOUBLE_EQ(f->head.nod_rad, h.nod_rad);
      bool any = false;
      for (std::uint8_t b : f->image.data) any = any || b != 0;
      EXPECT_TRUE(any) << "frame " << frames << " is all zero";
    }
  }
  EXPECT_EQ(frames, 7);  // t = 0.002, 0.034, 0.068, 0.1, 0.134, 0.168, 0.2
}

// The YCbCr frame is the rendered RGB through BT.601 full range: Y against the textbook float
// formula, and back to RGB within the 8-bit rounding of the round trip.
TEST(Camera, YCbCrFrameConvertsBackToTheRgbFrame) {
  World world;
  Diagnostics d;
  world = *load_world(
      std::filesystem::path(PAWPRINT_SOURCE_DIR) / "configs/worlds/green_carpet_disc.yaml", d);
  SimOptions o;
  o.frame_format = PixelFormat::ycbcr_ers7;
  Simulator sim(robot(), world, o);
  JointCommand look_down;
  look_down.target_rad[index_of(JointId::head_tilt)] = -0.9;
  sim.command(look_down);
  sim.advance_to(0.5);
  sim.take_frame();
  sim.advance_to(0.5 + 1.0 / 30.0);
  const auto frame = sim.take_frame();
  ASSERT_TRUE(frame.has_value());
  const Image rgb = sim.render_head();  // same state: no step since the capture
  const Image& ycc = frame->image;
  ASSERT_EQ(ycc.format, PixelFormat::ycbcr_ers7);
  ASSERT_EQ(ycc.width, rgb.width);
  const Image back = vision::ycbcr_ers7_to_rgb(ycc);
  int worst_y = 0, worst_rgb = 0, chroma_pixels = 0;
  for (int v = 0; v < rgb.height; ++v)
    for (int u = 0; u < rgb.width; ++u) {
      const std::uint8_t* p = rgb.row(v) + 3 * u;
      const double y = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
      // Row v of the ERS-7 layout: Y row, Cr row, Cb row.
      worst_y = std::max(worst_y, static_cast<int>(std::lround(std::fabs(ycc.row(v)[u] - y))));
      chroma_pixels += ycc.row(v)[rgb.width + u] != 128;
      for (int c = 0; c < 3; ++c)
        worst_rgb = std::max(worst_rgb, std::abs(int(back.row(v)[3 * u + c]) - int(p[c])));
    }
  EXPECT_LE(worst_y, 1);
  EXPECT_LE(worst_rgb, 3);
  EXPECT_GT(chroma_pixels, rgb.width * rgb.height / 2);  // a green carpet is not grey
}

// hough_shape on the reach behaviour's view from its locate pose of a mark next to the left front
// paw, whose ball hides part of it (seen in 200-episode evals: without handling the bite in the
// outline, no square was found and the mark ended `unreachable`). Expected: the centroid of the
// red pixels MuJoCo rendered (what is left visible; the detector reports the visible centroid),
// and the paw must really hide part of the mark's projected outline.
TEST(Camera, HoughShapeFindsAMarkThePawPartlyHides) {
  World world = default_world();
  Mark mark;
  mark.name = "target";
  mark.size_m = 0.04;
  mark.colour = {220 / 255.0, 20 / 255.0, 20 / 255.0};
  // A mark of a failing eval episode (world frame, robot starting at the origin facing +x): the
  // left front paw's ball stands on one corner of the 4 cm square once the robot has crouched.
  mark.position_m = {0.1025, 0.0543};
  mark.yaw_rad = 1.53;
  world.marks.push_back(mark);
  Simulator sim(robot(), world, physics_only());
  // As the behaviour's initialise state: from the default stand, smoothly into the crouch (the
  // feet stay where they stood), head at the locate pose of behaviors/reach_mark.yaml.
  const JointVector stand = robot()->default_posture();
  JointVector crouch = robot()->posture("reach_crouch");
  set_head_angles(crouch, HeadAngles{-1.30, 0.33, -0.2});
  for (int i = 1; i <= 75; ++i) {
    JointCommand c;
    for (std::size_t j = 0; j < kJointCount; ++j)
      c.target_rad[j] = stand[j] + (crouch[j] - stand[j]) * i / 75.0;
    sim.command(c);
    sim.advance_to(i * 0.032);
  }
  sim.advance_to(3.0);
  const Image img = sim.render_head();

  long n_red = 0;
  Eigen::Vector2d sum_red = Eigen::Vector2d::Zero();
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const std::uint8_t* p = img.row(v) + 3 * u;
      if (p[0] > 60 && p[0] > 2 * p[1] && p[0] > 2 * p[2])
        sum_red += Eigen::Vector2d(u, v), ++n_red;
    }
  ASSERT_GT(n_red, 500);
  // The mark's top face, projected with the camera pose the simulator reports (inside the frame:
  // only the paw hides anything).
  const PinholeIntrinsics& k = robot()->camera().intrinsics();
  const Pose body = sim.body_pose();
  const CameraPose cam_b = sim.camera_in_body();
  const Eigen::Vector3d cam_w = body.rotation * cam_b.position_m + body.position_m;
  const Eigen::Matrix3d axes_w = body.rotation * cam_b.axes;
  std::vector<Eigen::Vector2d> corners;
  for (const auto& e : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1), Eigen::Vector2d(-1, -1),
                        Eigen::Vector2d(1, -1)}) {
    const Eigen::Vector2d off = Eigen::Rotation2Dd(mark.yaw_rad) * (0.5 * mark.size_m * e);
    const Eigen::Vector3d p(mark.position_m.x() + off.x(), mark.position_m.y() + off.y(),
                            sim.mark("target").top_z_m);
    const auto px = project(k, axes_w.transpose() * (p - cam_w));
    ASSERT_TRUE(px.has_value());
    EXPECT_TRUE(px->x() >= 0 && px->y() >= 0 && px->x() < k.width_px && px->y() < k.height_px)
        << "corner " << px->transpose() << " outside the frame";
    corners.push_back(*px);
  }
  double area = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[(i + 1) % 4];
    area += a.x() * b.y() - b.x() * a.y();
  }
  area = std::abs(area) / 2;
  EXPECT_LT(static_cast<double>(n_red), 0.93 * area) << "the paw hides too little of the mark";
  EXPECT_GT(static_cast<double>(n_red), 0.6 * area);

  auto hough = test::configured_plugin<Detector>("hough_shape");
  ASSERT_NE(hough, nullptr);
  CameraFrame frame;
  frame.image = img;
  const std::vector<Detection> marks = hough->detect(frame, nullptr);
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_EQ(marks[0].shape, "square");
  const Eigen::Vector2d visible = sum_red / static_cast<double>(n_red);
  EXPECT_LT((marks[0].centre_px - visible).norm(), 1.5)
      << "detected " << marks[0].centre_px.transpose() << ", red pixels' centroid "
      << visible.transpose();
}

TEST(Physics, StandsStillFor30Seconds) {
  Simulator sim(robot(), default_world(), physics_only());
  sim.advance_to(1.0);  // settle into the contacts
  const Pose start = sim.body_pose();
  double worst_tilt_change = 0.0;
  for (int s = 2; s <= 31; ++s) {
    sim.advance_to(s);
    worst_tilt_change =
        std::max(worst_tilt_change, angle_between(sim.body_pose().rotation, start.rotation));
    ASSERT_FALSE(sim.fallen()) << "at " << s << " s";
  }
  const Pose end = sim.body_pose();
  EXPECT_LT((end.position_m - start.position_m).head<2>().norm(), 1e-3);
  EXPECT_LT(std::fabs(end.position_m.z() - start.position_m.z()), 1e-3);
  EXPECT_LT(worst_tilt_change * 180.0 / kPi, 0.2);
  for (bool c : sim.paw_contacts()) EXPECT_TRUE(c);
  RecordProperty("drift_m", std::to_string((end.position_m - start.position_m).norm()));
}

// Lift the front-left paw: straight away (the COM is outside the other three feet: tips over),
// and after the kinematics' balance shift (stays up on three feet).
JointVector lifted(JointVector q) {
  q[index_of(JointId::lf_j1)] += 0.6;
  q[index_of(JointId::lf_j3)] += 0.9;
  return q;
}
void command_all(Simulator& sim, const JointVector& q) {
  JointCommand c;
  for (std::size_t i = 0; i < kJointCount; ++i) c.target_rad[i] = q[i];
  sim.command(c);
}

// The default stand with every ball centre raised by `dz` in the body frame (exact IK): bent
// knees leave the legs room for the balance shift.
JointVector crouched(double dz) {
  JointVector q = robot()->clamp(robot()->default_posture());
  for (Leg leg : kAllLegs) {
    const LegAngles now = leg_angles(q, leg);
    const Eigen::Vector3d target =
        robot()->leg_points(leg, now).ball_centre_m + Eigen::Vector3d(0, 0, dz);
    const IkResult r = robot()->solve_leg(leg, target, FootPoint::ball_centre, now);
    if (!r.ok()) throw std::runtime_error("crouch out of reach");
    set_leg_angles(q, leg, r.angles_rad);
  }
  return q;
}

TEST(Physics, LiftingAPawWithoutWeightShiftTipsOver) {
  Simulator sim(robot(), default_world(), physics_only());
  const JointVector stand = crouched(0.02);  // the same start as the test below
  sim.set_state(sim.standing_pose(stand), stand);
  sim.advance_to(0.5);
  ASSERT_FALSE(sim.fallen());
  ASSERT_LT(sim.trunk_tilt_rad(), 0.1);
  command_all(sim, lifted(stand));
  bool fell = false;
  for (double t = 0.6; t <= 3.5 && !fell; t += 0.1) {
    sim.advance_to(t);
    fell = sim.fallen() || sim.trunk_tilt_rad() > 0.35;
  }
  EXPECT_TRUE(fell) << "tilt " << sim.trunk_tilt_rad();
}

TEST(Physics, LiftingAPawAfterTheBalanceShiftStaysUp) {
  World world = default_world();
  Simulator sim(robot(), world, physics_only());
  const JointVector stand = crouched(0.02);
  sim.set_state(sim.standing_pose(stand), stand);
  sim.advance_to(0.5);
  const LiftShift shift = shift_for_lift(*robot(), stand, Leg::LF);
  ASSERT_LT(shift.margin_before_m, 0.0);  // without the shift the COM is outside: see above
  ASSERT_TRUE(shift.ok()) << shift.reason;
  command_all(sim, shift.joints_after);
  sim.advance_to(2.0);
  command_all(sim, lifted(shift.joints_after));
  double worst_tilt = 0.0;
  for (double t = 2.1; t <= 5.0; t += 0.1) {
    sim.advance_to(t);
    worst_tilt = std::max(worst_tilt, sim.trunk_tilt_rad());
    ASSERT_FALSE(sim.fallen()) << "at " << t;
  }
  EXPECT_LT(worst_tilt, 0.2);
  const auto contacts = sim.paw_contacts();
  EXPECT_FALSE(contacts[static_cast<std::size_t>(Leg::LF)]);
  EXPECT_TRUE(contacts[static_cast<std::size_t>(Leg::RF)]);
  EXPECT_TRUE(contacts[static_cast<std::size_t>(Leg::LH)]);
  EXPECT_TRUE(contacts[static_cast<std::size_t>(Leg::RH)]);
}

TEST(Supervisor, MovingMarkFollowsPathAndResetIsDeterministic) {
  World world = default_world();
  Mark m;
  m.name = "walker";
  m.position_m = {0.3, 0.0};
  m.path = MarkPath{{{0.3, 0.2}}, 0.1, true};
  world.marks.push_back(m);
  SimOptions o = physics_only();
  o.joint_noise_rad = 0.001;
  Simulator sim(robot(), world, o);
  sim.advance_to(1.0);
  EXPECT_NEAR((sim.mark("walker").position_m - Eigen::Vector2d(0.3, 0.1)).norm(), 0.0, 1e-3);
  sim.advance_to(3.0);  // 0.3 m along a 0.4 m loop: back on the way home
  EXPECT_NEAR((sim.mark("walker").position_m - Eigen::Vector2d(0.3, 0.1)).norm(), 0.0, 1e-3);
  const JointVector a = sim.measured_joints();
  const Pose pa = sim.body_pose();
  sim.reset();
  EXPECT_EQ(sim.time_s(), 0.0);
  sim.advance_to(3.0);
  const JointVector b = sim.measured_joints();
  for (std::size_t i = 0; i < kJointCount; ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_EQ(pa.position_m, sim.body_pose().position_m);
  sim.place_mark("walker", {0.5, 0.5}, 0.0);
  sim.advance_to(3.5);
  EXPECT_EQ(sim.mark("walker").position_m, Eigen::Vector2d(0.5, 0.5));  // placed: stays
  EXPECT_THROW(sim.mark("nobody"), std::out_of_range);
}

// End to end through the framework: a config with the simulator as backend, the colour-mask
// detector and hold_posture looking down; the scheduler drives read → grab → write → advance.
TEST(Pipeline, SchedulerDrivesTheSimulatorAndTheMarkIsDetected) {
  const std::string config = std::string(R"(
schema_version: 1
scheduler: { period_ms: 32 }
backend:
  plugin: mujoco_sim
  params: { world: )") + PAWPRINT_SOURCE_DIR +
                             R"(/configs/worlds/grey_floor_red_mark.yaml }
pipeline:
  detection: { plugin: color_mask }
behavior:
  plugin: hold_posture
  params: { head_rad: [-0.9, 0.0, 0.0], max_speed_rad_s: 2.0 }
)";
  SimClock clock;
  auto p = load_pipeline_text(config, "sim_pipeline.yaml", clock);
  p->activate();
  Scheduler s(*p, clock);
  std::size_t frames = 0, detected = 0;
  Eigen::Vector2d last_px = Eigen::Vector2d::Zero();
  s.run_until(
      [&] {
        const Perception& per = s.last_perception();
        if (per.frame != nullptr) ++frames;
        if (!per.detections.empty()) {
          ++detected;
          last_px = per.detections.front().centre_px;
        }
        return detected >= 3;
      },
      120);
  auto& sim = dynamic_cast<mujoco_sim::MujocoSim&>(*p->backend()).simulator();
  EXPECT_GE(frames, detected);
  EXPECT_GE(detected, 3u) << "frames " << frames;
  EXPECT_FALSE(sim.fallen());
  EXPECT_NEAR(sim.time_s(), clock.now_s(), 0.002);
  // The mark (0.25 m ahead, 2 cm left) is seen in the middle columns, left of centre or near it.
  EXPECT_GT(last_px.x(), 40.0);
  EXPECT_LT(last_px.x(), 168.0);
  p->deactivate();
}

}  // namespace
}  // namespace pawprint::sim
