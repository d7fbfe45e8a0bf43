// SPDX-License-Identifier: Apache-2.0
#include "simulator.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/vision/color.hpp"

namespace pawprint::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A mark is a thin patch lying on the floor; thin enough that a paw on it is "on the floor".
constexpr double kMarkThickness_m = 0.001;

// --- MJCF text helpers ------------------------------------------------------------------------

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}
std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}
std::string rgb3(const Rgb& c) { return num(c[0]) + " " + num(c[1]) + " " + num(c[2]); }
std::string rgba(const Rgb& c, double a = 1.0) {
  return num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + " " + num(a);
}
Eigen::Quaterniond yaw_quat(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}
std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

/// Mass, centre of mass and inertia (about the COM) of point masses, each a solid sphere of
/// radius `r`, with positions relative to `origin`.
std::string inertial(const std::vector<PointMass>& masses, const Eigen::Vector3d& origin, double r,
                     const Eigen::Vector3d* box_half = nullptr) {
  double total = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const PointMass& m : masses) {
    total += m.mass_kg;
    moment += m.mass_kg * (m.com_m - origin);
  }
  if (total <= 0.0) {
    // MuJoCo rejects massless moving bodies; a link without described mass gets a token one.
    return "<inertial pos=\"0 0 0\" mass=\"1e-5\" diaginertia=\"1e-9 1e-9 1e-9\"/>";
  }
  const Eigen::Vector3d com = moment / total;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const PointMass& m : masses) {
    const Eigen::Vector3d p = m.com_m - origin - com;
    inertia += m.mass_kg * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    inertia += (0.4 * m.mass_kg * r * r) * Eigen::Matrix3d::Identity();
  }
  if (box_half != nullptr) {
    // The trunk's mass spread over its box: realistic tipping needs realistic trunk inertia.
    const Eigen::Vector3d s = 2.0 * *box_half;
    inertia += Eigen::Vector3d(total / 12.0 * (s.y() * s.y() + s.z() * s.z()),
                               total / 12.0 * (s.x() * s.x() + s.z() * s.z()),
                               total / 12.0 * (s.x() * s.x() + s.y() * s.y()))
                   .asDiagonal();
  }
  return "<inertial pos=\"" + vec(com) + "\" mass=\"" + num(total) + "\" fullinertia=\"" +
         num(inertia(0, 0)) + " " + num(inertia(1, 1)) + " " + num(inertia(2, 2)) + " " +
         num(inertia(0, 1)) + " " + num(inertia(0, 2)) + " " + num(inertia(1, 2)) + "\"/>";
}

std::string joint_xml(const JointSpec& j, const SimOptions& o) {
  return "<joint name=\"" + std::string(joint_name(j.id)) + "\" type=\"hinge\" axis=\"" +
         vec(j.axis) + "\" range=\"" + num(j.limits.min_rad) + " " + num(j.limits.max_rad) +
         "\" damping=\"" + num(o.damping_nms_per_rad) + "\" armature=\"" + num(o.armature_kgm2) +
         "\"/>";
}

// Robot geoms collide with the world (contype 1) but not with each other.
constexpr const char* kRobotContact = "contype=\"2\" conaffinity=\"1\"";
constexpr const char* kVisualOnly = "contype=\"0\" conaffinity=\"0\"";
constexpr const char* kShellRgba = "0.82 0.82 0.85 1";
constexpr const char* kJointRgba = "0.25 0.25 0.28 1";

/// The trunk's box (visual and contact). The description has no trunk shape, so it is sized from
/// the leg anchors: it spans the J1 axes and sits between the J2 axes.
Eigen::Vector3d trunk_half_size(const RobotModel& model) {
  double x = 0.0, y = 0.0;
  for (const LegSpec& leg : model.description().legs) {
    x = std::max(x, std::fabs(leg.joints[0].point_m.x()));
    y = std::max(y, std::fabs(leg.joints[1].point_m.y()));
  }
  return {1.5 * x, 0.8 * y, 0.55 * y};
}

std::string build_mjcf(const RobotModel& model, const World& world, const SimOptions& o,
                       const Eigen::Vector3d& trunk_pos, const Eigen::Quaterniond& trunk_quat) {
  const RobotDescription& desc = model.description();
  const CameraSpec& cam = model.camera();
  const double r_ball = model.ball_radius_m();
  std::ostringstream x;
  x << "<mujoco model=\"" << desc.name << "\">\n";
  x << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
  x << "  <option timestep=\"" << num(o.timestep_s) << "\" integrator=\"Euler\"/>\n";
  x << "  <statistic extent=\"1\" center=\"0 0 0.1\"/>\n";
  x << "  <visual>\n";
  x << "    <global offwidth=\"" << std::max(o.third_width_px, cam.width_px) << "\" offheight=\""
    << std::max(o.third_height_px, cam.height_px) << "\"/>\n";
  x << "    <quality shadowsize=\"" << (o.shadows ? 2048 : 0) << "\" offsamples=\""
    << o.msaa_samples << "\"/>\n";
  const double amb = world.lighting.ambient;
  x << "    <headlight ambient=\"" << num(amb) << " " << num(amb) << " " << num(amb)
    << "\" diffuse=\"0 0 0\" specular=\"0 0 0\"/>\n";
  x << "    <map znear=\"0.005\" zfar=\"50\"/>\n";
  x << "  </visual>\n";

  // Floor texture. texuniform: texrepeat counts repetitions per metre.
  const Floor& f = world.floor;
  x << "  <asset>\n";
  // A dim gradient instead of black above the horizon (walls of a room, seen from far away).
  x << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" width=\"64\" "
       "height=\"64\" rgb1=\"0.55 0.58 0.62\" rgb2=\"0.3 0.3 0.32\"/>\n";
  switch (f.kind) {
    case FloorKind::plain:
      x << "    <texture name=\"floor\" type=\"2d\" builtin=\"flat\" width=\"8\" height=\"8\" "
           "rgb1=\""
        << rgb3(f.colour) << "\"/>\n";
      x << "    <material name=\"floor\" texture=\"floor\" texuniform=\"true\" texrepeat=\"1 "
           "1\"/>\n";
      break;
    case FloorKind::checker:
    case FloorKind::wood: {
      // The builtin checker is 2×2 squares per repetition; wood is the same pattern stretched
      // into staggered planks of two close colours.
      const std::string c1 = rgb3(f.colour);
      const std::string c2 = rgb3(f.colour2);
      x << "    <texture name=\"floor\" type=\"2d\" builtin=\"checker\" width=\"256\" "
           "height=\"256\" rgb1=\""
        << c1 << "\" rgb2=\"" << c2 << "\"/>\n";
      const double rx = 1.0 / (2.0 * f.tile_m);
      const double ry = f.kind == FloorKind::wood ? rx / 6.0 : rx;
      x << "    <material name=\"floor\" texture=\"floor\" texuniform=\"true\" texrepeat=\""
        << num(rx) << " " << num(ry) << "\"/>\n";
      break;
    }
    case FloorKind::carpet: {
      // Random texels of the second colour: a carpet's grain, one texel per tile_m.
      const std::string c1 = rgb3(f.colour);
      const std::string c2 = rgb3(f.colour2);
      x << "    <texture name=\"floor\" type=\"2d\" builtin=\"flat\" width=\"256\" height=\"256\" "
           "rgb1=\""
        << c1 << "\" mark=\"random\" random=\"0.35\" markrgb=\"" << c2 << "\"/>\n";
      const double rep = 1.0 / (256.0 * f.tile_m);
      x << "    <material name=\"floor\" texture=\"floor\" texuniform=\"true\" texrepeat=\""
        << num(rep) << " " << num(rep) << "\"/>\n";
      break;
    }
  }
  for (const Distractor& d : world.distractors)
    if (d.kind == DistractorKind::blob)  // a glare spot glows: emission is a material property
      x << "    <material name=\"glare_" << d.name << "\" emission=\"0.9\" rgba=\""
        << rgba(d.colour) << "\"/>\n";
  x << "  </asset>\n";

  x << "  <worldbody>\n";
  const Lighting& l = world.lighting;
  const double li = l.intensity;
  x << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 3\" dir=\"" << vec(l.direction)
    << "\" diffuse=\"" << num(li) << " " << num(li) << " " << num(li)
    << "\" specular=\"0.1 0.1 0.1\" castshadow=\"" << (o.shadows ? "true" : "false") << "\"/>\n";
  x << "    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" material=\"floor\" "
       "contype=\"1\" conaffinity=\"1\" friction=\""
    << num(o.friction) << " 0.005 0.0001\"/>\n";

  for (const Mark& m : world.marks) {
    x << "    <body name=\"mark_" << m.name << "\" mocap=\"true\" pos=\"" << num(m.position_m.x())
      << " " << num(m.position_m.y()) << " 0\" quat=\"" << quat(yaw_quat(m.yaw_rad)) << "\">\n";
    const double h = kMarkThickness_m / 2.0;
    if (m.shape == MarkShape::square)
      x << "      <geom type=\"box\" size=\"" << num(m.size_m / 2) << " " << num(m.size_m / 2)
        << " " << num(h) << "\"";
    else
      x << "      <geom type=\"cylinder\" size=\"" << num(m.size_m / 2) << " " << num(h) << "\"";
    x << " pos=\"0 0 " << num(h) << "\" rgba=\"" << rgba(m.colour) << "\" " << kVisualOnly
      << "/>\n";
    x << "    </body>\n";
  }
  for (const Distractor& d : world.distractors) {
    const double r = d.size_m / 2;
    const std::string at = num(d.position_m.x()) + " " + num(d.position_m.y()) + " ";
    switch (d.kind) {
      case DistractorKind::blob:  // a glare spot: flat, glowing, not solid
        x << "    <geom name=\"" << d.name << "\" type=\"ellipsoid\" size=\"" << num(r) << " "
          << num(0.7 * r) << " 0.001\" pos=\"" << at << "0.0012\" material=\"glare_" << d.name
          << "\" " << kVisualOnly << "/>\n";
        break;
      case DistractorKind::ball:
        x << "    <geom name=\"" << d.name << "\" type=\"sphere\" size=\"" << num(r) << "\" pos=\""
          << at << num(r) << "\" rgba=\"" << rgba(d.colour) << "\"/>\n";
        break;
      case DistractorKind::box:
        x << "    <geom name=\"" << d.name << "\" type=\"box\" size=\"" << num(r) << " " << num(r)
          << " " << num(r) << "\" pos=\"" << at << num(r) << "\" rgba=\"" << rgba(d.colour)
          << "\"/>\n";
        break;
    }
  }

  // The robot. Every body frame is parallel to the trunk frame at the zero pose and sits on its
  // joint's axis point, so MuJoCo's nested hinges are exactly the description's product of
  // exponentials.
  const Eigen::Vector3d half = trunk_half_size(model);
  x << "    <body name=\"trunk\" pos=\"" << vec(trunk_pos) << "\" quat=\"" << quat(trunk_quat)
    << "\">\n";
  x << "      <freejoint name=\"root\"/>\n";
  x << "      " << inertial(desc.body_masses, Eigen::Vector3d::Zero(), o.inertia_radius_m, &half)
    << "\n";
  x << "      <geom name=\"trunk\" type=\"box\" size=\"" << vec(half) << "\" rgba=\"" << kShellRgba
    << "\" " << kRobotContact << "/>\n";
  for (const LegSpec& leg : desc.legs) {
    const auto& j = leg.joints;
    const std::string name(leg_name(leg.leg));
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    x << "      <body name=\"" << joint_name(j[0].id) << "\" pos=\"" << vec(j[0].point_m)
      << "\">\n";
    x << "        " << joint_xml(j[0], o) << "\n";
    x << "        " << inertial(j[0].masses, j[0].point_m, o.inertia_radius_m) << "\n";
    x << "        <geom type=\"sphere\" size=\"" << num(1.2 * r_ball) << "\" rgba=\"" << kJointRgba
      << "\" " << kVisualOnly << "/>\n";
    x << "        <body name=\"" << joint_name(j[1].id) << "\" pos=\""
      << vec(j[1].point_m - j[0].point_m) << "\">\n";
    x << "          " << joint_xml(j[1], o) << "\n";
    x << "          " << inertial(j[1].masses, j[1].point_m, o.inertia_radius_m) << "\n";
    x << "          <geom type=\"capsule\" fromto=\"0 0 0 " << vec(j[2].point_m - j[1].point_m)
      << "\" size=\"" << num(r_ball) << "\" rgba=\"" << kShellRgba << "\" " << kVisualOnly
      << "/>\n";
    x << "          <body name=\"" << joint_name(j[2].id) << "\" pos=\""
      << vec(j[2].point_m - j[1].point_m) << "\">\n";
    x << "            " << joint_xml(j[2], o) << "\n";
    x << "            " << inertial(j[2].masses, j[2].point_m, o.inertia_radius_m) << "\n";
    const Eigen::Vector3d ball = leg.ball_centre_m - j[2].point_m;
    x << "            <geom type=\"capsule\" fromto=\"0 0 0 " << vec(ball) << "\" size=\""
      << num(0.8 * r_ball) << "\" rgba=\"" << kShellRgba << "\" " << kVisualOnly << "/>\n";
    x << "            <geom name=\"" << lower << "_paw\" type=\"sphere\" pos=\"" << vec(ball)
      << "\" size=\"" << num(r_ball) << "\" rgba=\"" << kJointRgba << "\" " << kRobotContact
      << " condim=\"3\" friction=\"" << num(o.friction) << " 0.005 0.0001\"/>\n";
    x << "          </body>\n        </body>\n      </body>\n";
  }
  const auto& h = desc.head.joints;
  x << "      <body name=\"" << joint_name(h[0].id) << "\" pos=\"" << vec(h[0].point_m) << "\">\n";
  x << "        " << joint_xml(h[0], o) << "\n";
  x << "        " << inertial(h[0].masses, h[0].point_m, o.inertia_radius_m) << "\n";
  x << "        <body name=\"" << joint_name(h[1].id) << "\" pos=\""
    << vec(h[1].point_m - h[0].point_m) << "\">\n";
  x << "          " << joint_xml(h[1], o) << "\n";
  x << "          " << inertial(h[1].masses, h[1].point_m, o.inertia_radius_m) << "\n";
  x << "          <geom type=\"capsule\" fromto=\"0 0 0 " << vec(h[2].point_m - h[1].point_m)
    << "\" size=\"" << num(r_ball) << "\" rgba=\"" << kJointRgba << "\" " << kVisualOnly << "/>\n";
  x << "          <body name=\"" << joint_name(h[2].id) << "\" pos=\""
    << vec(h[2].point_m - h[1].point_m) << "\">\n";
  x << "            " << joint_xml(h[2], o) << "\n";
  x << "            " << inertial(h[2].masses, h[2].point_m, o.inertia_radius_m) << "\n";
  // Head shell: a box between the nod axis and the camera, ending just behind the lens.
  const Eigen::Vector3d lens = desc.head.camera_position_m - h[2].point_m;
  const double len = lens.norm();
  x << "            <geom name=\"head\" type=\"box\" pos=\"" << vec(0.5 * lens) << "\" size=\""
    << num(0.45 * len) << " " << num(0.35 * len) << " " << num(0.35 * len) << "\" rgba=\""
    << kShellRgba << "\" " << kRobotContact << "/>\n";
  // MuJoCo cameras look along their −z with +y up: x = image right, y = −image down.
  const Eigen::Matrix3d& axes = desc.head.camera_axes;
  x << "            <camera name=\"head\" pos=\"" << vec(lens) << "\" xyaxes=\"" << vec(axes.col(0))
    << " " << vec(-axes.col(1)) << "\" fovy=\"" << num(cam.vertical_fov_rad * 180.0 / kPi)
    << "\"/>\n";
  x << "          </body>\n        </body>\n      </body>\n";
  x << "    </body>\n";
  x << "  </worldbody>\n";

  x << "  <actuator>\n";
  auto actuator = [&](const JointSpec& j) {
    x << "    <position name=\"" << joint_name(j.id) << "\" joint=\"" << joint_name(j.id)
      << "\" kp=\"" << num(o.kp_nm_per_rad) << "\" ctrlrange=\"" << num(j.limits.min_rad) << " "
      << num(j.limits.max_rad) << "\" forcerange=\"" << num(-o.max_torque_nm) << " "
      << num(o.max_torque_nm) << "\"/>\n";
  };
  for (const JointSpec& j : h) actuator(j);
  for (const LegSpec& leg : desc.legs)
    for (const JointSpec& j : leg.joints) actuator(j);
  x << "  </actuator>\n";
  x << "</mujoco>\n";
  return x.str();
}

[[noreturn]] void mujoco_error(const char* message) {
  throw BackendError(std::string("MuJoCo error: ") + message);
}
void mujoco_warning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

Eigen::Matrix3d row_major(const mjtNum* m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[3 * i + j];
  return r;
}

}  // namespace

void install_mujoco_error_handlers() {
  // Throwing through MuJoCo's C frames is fine on x86-64 Linux (unwind tables are the default);
  // the alternative is MuJoCo's own handler, which exits the process.
  mju_user_error = mujoco_error;
  mju_user_warning = mujoco_warning;
}

// --- Offscreen renderer -------------------------------------------------------------------------

struct Simulator::Renderer {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
  mjvScene scene;
  mjrContext context;
  mjvOption option;

  Renderer(const mjModel* m, bool shadows, bool sky) {
    width = m->vis.global.offwidth;
    height = m->vis.global.offheight;
    gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (gl == nullptr) throw BackendError("OSMesaCreateContextExt failed");
    buffer.resize(static_cast<std::size_t>(width) * height * 4);
    make_current();
    mjv_defaultOption(&option);
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_makeScene(m, &scene, 2000);
    mjr_makeContext(m, &context, mjFONTSCALE_100);
    scene.flags[mjRND_SHADOW] = shadows ? 1 : 0;
    scene.flags[mjRND_SKYBOX] = sky ? 1 : 0;
  }
  ~Renderer() {
    make_current();
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    // Unbind first: Mesa frees a context's framebuffer only when it is no longer current.
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(gl);
  }
  /// The context must be current in the calling thread, or every GL call silently does
  /// nothing and the image stays all zero; so make it current before each use.
  void make_current() {
    if (!OSMesaMakeCurrent(gl, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw BackendError("OSMesaMakeCurrent failed");
  }
};

// --- Simulator -----------------------------------------------------------------------------------

Simulator::Simulator(std::shared_ptr<const RobotModel> robot, World world, SimOptions options)
    : robot_(std::move(robot)), world_(std::move(world)), options_(options) {
  if (!robot_) throw BackendError("mujoco_sim: no robot model");
  install_mujoco_error_handlers();
  JointVector start = robot_->default_posture();
  try {
    if (!world_.robot.posture.empty()) start = robot_->posture(world_.robot.posture);
  } catch (const std::out_of_range& e) {
    throw BackendError("mujoco_sim: world '" + world_.name + "': " + e.what());
  }
  const Pose pose = standing_pose(start);
  mjcf_ = build_mjcf(*robot_, world_, options_, pose.position_m, Eigen::Quaterniond(pose.rotation));

  // 2.2.2 has no "load from string": go through a one-file virtual file system.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "pawprint_ers7.xml";
  mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(mjcf_.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], mjcf_.data(), mjcf_.size());
  char error[1000] = "";
  m_ = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m_ == nullptr)
    throw BackendError(std::string("mujoco_sim: model does not compile: ") + error);
  d_ = mj_makeData(m_);

  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto id = static_cast<JointId>(i);
    const std::string name(joint_name(id));
    const int j = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
    qpos_adr_[i] = j < 0 ? -1 : m_->jnt_qposadr[j];
    dof_adr_[i] = j < 0 ? -1 : m_->jnt_dofadr[j];
    actuator_[i] = mj_name2id(m_, mjOBJ_ACTUATOR, name.c_str());
    max_speed_[i] = robot_->max_speed_rad_s(id);
  }
  for (Leg leg : kAllLegs) {
    std::string lower(leg_name(leg));
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    paw_geom_[static_cast<std::size_t>(leg)] = mj_name2id(m_, mjOBJ_GEOM, (lower + "_paw").c_str());
  }
  body_geoms_ = {mj_name2id(m_, mjOBJ_GEOM, "trunk"), mj_name2id(m_, mjOBJ_GEOM, "head")};
  floor_geom_ = mj_name2id(m_, mjOBJ_GEOM, "floor");
  trunk_body_ = mj_name2id(m_, mjOBJ_BODY, "trunk");
  head_camera_ = mj_name2id(m_, mjOBJ_CAMERA, "head");
  for (const Mark& mk : world_.marks) {
    const int body = mj_name2id(m_, mjOBJ_BODY, ("mark_" + mk.name).c_str());
    mark_mocap_.push_back(m_->body_mocapid[body]);
  }
  reset(options_.seed);
}

Simulator::~Simulator() {
  renderer_.reset();
  if (d_ != nullptr) mj_deleteData(d_);
  if (m_ != nullptr) mj_deleteModel(m_);
}

Pose Simulator::standing_pose(const JointVector& joints) const {
  // The kinematics' stance: the floor tangent to the supporting balls, body height and attitude.
  const Stance stance = compute_stance(*robot_, joints);
  Pose p;
  p.position_m = {world_.robot.position_m.x(), world_.robot.position_m.y(), stance.body_height_m};
  p.rotation = (Eigen::AngleAxisd(world_.robot.yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(stance.pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(stance.roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return p;
}

void Simulator::reset(std::uint64_t seed) {
  mj_resetData(m_, d_);
  rng_.seed(seed);
  clamp_counts_.fill(0);
  JointVector start = robot_->default_posture();
  if (!world_.robot.posture.empty()) start = robot_->posture(world_.robot.posture);
  start = robot_->clamp(start);
  mark_follows_.assign(world_.marks.size(), true);
  mark_pose_.clear();
  for (const Mark& mk : world_.marks)
    mark_pose_.emplace_back(mk.position_m.x(), mk.position_m.y(), mk.yaw_rad);
  frame_sequence_ = 0;
  pending_frame_.reset();
  next_capture_s_ = 0.0;
  set_state(standing_pose(start), start);
}

void Simulator::set_state(const Pose& body, const JointVector& joints) {
  const int root = m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, "root")];
  const Eigen::Quaterniond q(body.rotation);
  for (int i = 0; i < 3; ++i) d_->qpos[root + i] = body.position_m[i];
  d_->qpos[root + 3] = q.w();
  d_->qpos[root + 4] = q.x();
  d_->qpos[root + 5] = q.y();
  d_->qpos[root + 6] = q.z();
  for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = 0.0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (qpos_adr_[i] >= 0) d_->qpos[qpos_adr_[i]] = joints[i];
    target_[i] = setpoint_[i] = robot_->limits(static_cast<JointId>(i)).clamp(joints[i]);
    if (actuator_[i] >= 0) d_->ctrl[actuator_[i]] = setpoint_[i];
  }
  update_marks();
  mj_forward(m_, d_);
}

double Simulator::time_s() const { return d_->time; }

void Simulator::update_marks() {
  for (std::size_t k = 0; k < world_.marks.size(); ++k) {
    const Mark& mk = world_.marks[k];
    if (mark_follows_[k] && mk.path && mk.path->speed_m_s > 0.0) {
      // A closed (loop) or open polyline from the start position through the waypoints.
      std::vector<Eigen::Vector2d> pts{mk.position_m};
      pts.insert(pts.end(), mk.path->waypoints_m.begin(), mk.path->waypoints_m.end());
      if (mk.path->loop) pts.push_back(mk.position_m);
      double length = 0.0;
      for (std::size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
      double s = mk.path->speed_m_s * d_->time;
      s = mk.path->loop && length > 0.0 ? std::fmod(s, length) : std::min(s, length);
      Eigen::Vector2d at = pts.back();
      for (std::size_t i = 1; i < pts.size(); ++i) {
        const double seg = (pts[i] - pts[i - 1]).norm();
        if (s <= seg && seg > 0.0) {
          at = pts[i - 1] + (s / seg) * (pts[i] - pts[i - 1]);
          break;
        }
        s -= seg;
      }
      mark_pose_[k].head<2>() = at;
    }
    const int mocap = mark_mocap_[k];
    d_->mocap_pos[3 * mocap + 0] = mark_pose_[k].x();
    d_->mocap_pos[3 * mocap + 1] = mark_pose_[k].y();
    d_->mocap_pos[3 * mocap + 2] = 0.0;
    const Eigen::Quaterniond q = yaw_quat(mark_pose_[k].z());
    d_->mocap_quat[4 * mocap + 0] = q.w();
    d_->mocap_quat[4 * mocap + 1] = q.x();
    d_->mocap_quat[4 * mocap + 2] = q.y();
    d_->mocap_quat[4 * mocap + 3] = q.z();
  }
}

void Simulator::step() {
  // Servos move their setpoint towards the target no faster than the joint's max speed.
  const double dt = m_->opt.timestep;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const double v = max_speed_[i] * dt;
    setpoint_[i] += std::clamp(target_[i] - setpoint_[i], -v, v);
    if (actuator_[i] >= 0) d_->ctrl[actuator_[i]] = setpoint_[i];
  }
  update_marks();
  mj_step(m_, d_);
  if (options_.camera_rate_hz > 0.0 && d_->time + 1e-9 >= next_capture_s_) {
    CameraFrame frame;
    frame.image = options_.frame_format == PixelFormat::ycbcr_ers7
                      ? vision::rgb_to_ycbcr_ers7(render_head())
                      : render_head();
    frame.timestamp_s = d_->time;
    frame.sequence = frame_sequence_++;
    frame.head.tilt_rad = d_->qpos[qpos_adr_[index_of(JointId::head_tilt)]];
    frame.head.pan_rad = d_->qpos[qpos_adr_[index_of(JointId::head_pan)]];
    frame.head.nod_rad = d_->qpos[qpos_adr_[index_of(JointId::head_nod)]];
    pending_frame_ = std::move(frame);
    const double period = 1.0 / options_.camera_rate_hz;
    while (next_capture_s_ <= d_->time + 1e-9) next_capture_s_ += period;
  }
}

void Simulator::advance_to(double t_s) {
  const double dt = m_->opt.timestep;
  while (d_->time < t_s - 0.5 * dt) step();
}

WriteReport Simulator::command(const JointCommand& command) {
  WriteReport report;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!command.target_rad[i]) continue;
    const double wanted = *command.target_rad[i];
    const double clamped = robot_->limits(static_cast<JointId>(i)).clamp(wanted);
    if (!(clamped == wanted)) {
      report.clamped.push_back(static_cast<JointId>(i));
      ++clamp_counts_[i];
    }
    target_[i] = clamped;
  }
  return report;
}

JointVector Simulator::measured_joints() {
  JointVector q{};
  std::normal_distribution<double> noise(0.0, options_.joint_noise_rad);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    q[i] = qpos_adr_[i] >= 0 ? d_->qpos[qpos_adr_[i]] : setpoint_[i];
    if (options_.joint_noise_rad > 0.0) q[i] += noise(rng_);
  }
  return q;
}

std::array<bool, 4> Simulator::paw_contacts() const {
  std::array<bool, 4> c{};
  for (int i = 0; i < d_->ncon; ++i)
    for (std::size_t k = 0; k < 4; ++k)
      if (d_->contact[i].geom1 == paw_geom_[k] || d_->contact[i].geom2 == paw_geom_[k]) c[k] = true;
  return c;
}

std::optional<CameraFrame> Simulator::take_frame() {
  std::optional<CameraFrame> f = std::move(pending_frame_);
  pending_frame_.reset();
  return f;
}

Image Simulator::render(int camera_id, int width, int height, double azimuth, double elevation,
                        double distance) {
  if (!renderer_) renderer_ = std::make_unique<Renderer>(m_, options_.shadows, options_.sky);
  if (width > renderer_->width || height > renderer_->height)
    throw BackendError("mujoco_sim: view larger than the offscreen buffer");
  renderer_->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &renderer_->context);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  if (camera_id >= 0) {
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = camera_id;
  } else {
    cam.type = mjCAMERA_TRACKING;
    cam.trackbodyid = trunk_body_;
    cam.azimuth = azimuth;
    cam.elevation = elevation;
    cam.distance = distance;
  }
  mjv_updateScene(m_, d_, &renderer_->option, nullptr, &cam, mjCAT_ALL, &renderer_->scene);
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &renderer_->scene, &renderer_->context);
  Image flipped = Image::make(width, height, PixelFormat::rgb8);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &renderer_->context);
  // GL rows are bottom-up.
  bool any = false;
  for (int v = 0; v < height; ++v) {
    const unsigned char* src = rgb.data() + static_cast<std::size_t>(height - 1 - v) * width * 3;
    std::memcpy(flipped.row(v), src, static_cast<std::size_t>(width) * 3);
  }
  for (unsigned char b : rgb) any = any || b != 0;
  if (!any) throw BackendError("mujoco_sim: rendered an all-zero image (no current GL context?)");
  return flipped;
}

Image Simulator::render_head() {
  return render(head_camera_, robot_->camera().width_px, robot_->camera().height_px, 0, 0, 0);
}

Image Simulator::render_third_person(int width_px, int height_px, double azimuth_deg,
                                     double elevation_deg, double distance_m) {
  return render(-1, width_px, height_px, azimuth_deg, elevation_deg, distance_m);
}

Pose Simulator::body_pose() const {
  Pose p;
  p.position_m = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * trunk_body_);
  p.rotation = row_major(d_->xmat + 9 * trunk_body_);
  return p;
}

double Simulator::trunk_tilt_rad() const {
  const double cz = std::clamp(body_pose().rotation(2, 2), -1.0, 1.0);
  return std::acos(cz);
}

bool Simulator::fallen() const {
  if (trunk_tilt_rad() > options_.fall_tilt_rad) return true;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    for (int g : body_geoms_)
      if ((c.geom1 == g && c.geom2 == floor_geom_) || (c.geom2 == g && c.geom1 == floor_geom_))
        return true;
  }
  return false;
}

std::array<PawTruth, 4> Simulator::paw_truth() const {
  std::array<PawTruth, 4> t;
  for (std::size_t k = 0; k < 4; ++k)
    t[k].ball_centre_m = Eigen::Map<const Eigen::Vector3d>(d_->geom_xpos + 3 * paw_geom_[k]);
  for (int i = 0; i < d_->ncon; ++i)
    for (std::size_t k = 0; k < 4; ++k)
      if (d_->contact[i].geom1 == paw_geom_[k] || d_->contact[i].geom2 == paw_geom_[k]) {
        t[k].in_contact = true;
        t[k].contact_m = Eigen::Map<const Eigen::Vector3d>(d_->contact[i].pos);
      }
  return t;
}

std::vector<std::string> Simulator::mark_names() const {
  std::vector<std::string> n;
  for (const Mark& m : world_.marks) n.push_back(m.name);
  return n;
}

MarkTruth Simulator::mark(const std::string& name) const {
  for (std::size_t k = 0; k < world_.marks.size(); ++k)
    if (world_.marks[k].name == name)
      return {mark_pose_[k].head<2>(), mark_pose_[k].z(), kMarkThickness_m};
  throw std::out_of_range("no mark named '" + name + "'");
}

void Simulator::place_mark(const std::string& name, const Eigen::Vector2d& position_m,
                           double yaw_rad) {
  for (std::size_t k = 0; k < world_.marks.size(); ++k)
    if (world_.marks[k].name == name) {
      mark_follows_[k] = false;
      mark_pose_[k] = {position_m.x(), position_m.y(), yaw_rad};
      update_marks();
      mj_kinematics(m_, d_);
      return;
    }
  throw std::out_of_range("no mark named '" + name + "'");
}

Eigen::Vector3d Simulator::ball_centre_in_body(Leg leg) const {
  const Pose b = body_pose();
  const Eigen::Vector3d w = Eigen::Map<const Eigen::Vector3d>(
      d_->geom_xpos + 3 * paw_geom_[static_cast<std::size_t>(leg)]);
  return b.rotation.transpose() * (w - b.position_m);
}

CameraPose Simulator::camera_in_body() const {
  const Pose b = body_pose();
  const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d_->cam_xpos + 3 * head_camera_);
  const Eigen::Matrix3d r = row_major(d_->cam_xmat + 9 * head_camera_);
  CameraPose c;
  c.position_m = b.rotation.transpose() * (p - b.position_m);
  Eigen::Matrix3d axes;
  axes << r.col(0), -r.col(1), -r.col(2);  // MuJoCo x right, y up, looking along −z
  c.axes = b.rotation.transpose() * axes;
  return c;
}

}  // namespace pawprint::sim
