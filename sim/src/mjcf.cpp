// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pawprint/core/diagnostics.hpp"
#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
/// A ball's or box's mass (a toy's: the robot weighs about 1.6 kg).
constexpr double kLooseObjectKg = 0.05;

/// The description's shapes carried by `link` (nullopt: the trunk) as geoms of that link's body,
/// whose frame sits at `origin` (the joint's axis point; the body origin for the trunk) with the
/// body's axes at the zero pose. Contact shapes on a leg link are feet: condim 3 and the floor
/// friction of the options; the other contact shapes (trunk, head) keep MuJoCo's defaults.
std::string shape_geoms(const RobotDescription& desc, const std::optional<JointId>& link,
                        const Eigen::Vector3d& origin, const SimOptions& o,
                        const std::string& indent) {
  std::ostringstream x;
  const bool leg_link = link && *link != JointId::head_tilt && *link != JointId::head_pan &&
                        *link != JointId::head_nod;
  for (const LinkShape& s : desc.shapes) {
    if (s.link != link) continue;
    x << indent << "<geom name=\"" << s.name << "\" type=\"" << shape_kind_name(s.kind) << "\"";
    switch (s.kind) {
      case ShapeKind::sphere:
        x << " pos=\"" << vec(s.a_m - origin) << "\" size=\"" << num(s.radius_m) << "\"";
        break;
      case ShapeKind::capsule:
        x << " fromto=\"" << vec(s.a_m - origin) << " " << vec(s.b_m - origin) << "\" size=\""
          << num(s.radius_m) << "\"";
        break;
      case ShapeKind::box:
        x << " pos=\"" << vec(s.a_m - origin) << "\" size=\"" << vec(s.half_size_m) << "\"";
        break;
    }
    x << " rgba=\"" << num(s.rgba[0]) << " " << num(s.rgba[1]) << " " << num(s.rgba[2]) << " "
      << num(s.rgba[3]) << "\" " << (s.collides ? kRobotContact : kVisualOnly);
    if (s.collides && leg_link)
      x << " condim=\"3\" friction=\"" << num(o.friction) << " 0.005 0.0001\"";
    x << "/>\n";
  }
  return x.str();
}

/// The trunk shape's box (its half sizes spread the trunk's mass for a realistic inertia).
std::optional<Eigen::Vector3d> trunk_box_half_size(const RobotDescription& desc) {
  for (const LinkShape& s : desc.shapes)
    if (!s.link && s.name == "trunk" && s.kind == ShapeKind::box) return s.half_size_m;
  return std::nullopt;
}

}  // namespace

std::string build_mjcf(const RobotModel& model, const World& world, const SimOptions& o,
                       const Eigen::Vector3d& trunk_pos, const Eigen::Quaterniond& trunk_quat) {
  const RobotDescription& desc = model.description();
  const CameraSpec& cam = model.camera();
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
      // A ball or a box is a loose object, as on a real floor: a free body the robot pushes
      // aside when its head or a paw meets it. (A fixed one turned the robot by up to 13 degrees
      // when the lowered head met it, so the robot no longer stood where it had been judged.)
      case DistractorKind::ball:
      case DistractorKind::box: {
        const bool ball = d.kind == DistractorKind::ball;
        const std::string size = ball ? num(r) : num(r) + " " + num(r) + " " + num(r);
        x << "    <body name=\"" << d.name << "_body\" pos=\"" << at << num(r) << "\">\n"
          << "      <freejoint/>\n"
          << "      <geom name=\"" << d.name << "\" type=\"" << (ball ? "sphere" : "box")
          << "\" size=\"" << size << "\" mass=\"" << num(kLooseObjectKg) << "\" rgba=\""
          << rgba(d.colour) << "\"/>\n"
          << "    </body>\n";
        break;
      }
      case DistractorKind::cup: {
        // Loose like a ball or a box. The open top: a disc of the cup's colour in shadow on the
        // top face, inside the rim (visual only; the solid is the outer cylinder).
        const double half_height = 0.6 * d.size_m;
        const Rgb inside{0.35 * d.colour[0], 0.35 * d.colour[1], 0.35 * d.colour[2]};
        x << "    <body name=\"" << d.name << "_body\" pos=\"" << at << num(half_height) << "\">\n"
          << "      <freejoint/>\n"
          << "      <geom name=\"" << d.name << "\" type=\"cylinder\" size=\"" << num(r) << " "
          << num(half_height) << "\" mass=\"" << num(kLooseObjectKg) << "\" rgba=\""
          << rgba(d.colour) << "\"/>\n"
          << "      <geom name=\"" << d.name << "_inside\" type=\"cylinder\" size=\""
          << num(0.9 * r) << " 0.0005\" pos=\"0 0 " << num(half_height + 0.0005) << "\" rgba=\""
          << rgba(inside) << "\" " << kVisualOnly << "/>\n"
          << "    </body>\n";
        break;
      }
      case DistractorKind::patch:  // flat on the floor, like a disc mark (and as thin)
        x << "    <geom name=\"" << d.name << "\" type=\"cylinder\" size=\"" << num(r) << " "
          << num(kMarkThickness_m / 2.0) << "\" pos=\"" << at << num(kMarkThickness_m / 2.0)
          << "\" rgba=\"" << rgba(d.colour) << "\" " << kVisualOnly << "/>\n";
        break;
      case DistractorKind::square_patch:  // flat on the floor, like a square mark at yaw 0
        x << "    <geom name=\"" << d.name << "\" type=\"box\" size=\"" << num(r) << " " << num(r)
          << " " << num(kMarkThickness_m / 2.0) << "\" pos=\"" << at << num(kMarkThickness_m / 2.0)
          << "\" rgba=\"" << rgba(d.colour) << "\" " << kVisualOnly << "/>\n";
        break;
    }
  }

  // The robot. Every body frame is parallel to the trunk frame at the zero pose and sits on its
  // joint's axis point, so MuJoCo's nested hinges are exactly the description's product of
  // exponentials.
  // The simulator finds the paws, the trunk and the head by their shape names.
  if (const std::vector<std::string> missing = missing_link_shapes(desc); !missing.empty()) {
    throw std::invalid_argument("the robot description " +
                                (desc.source.empty() ? desc.name : desc.source.string()) +
                                " has no shapes for " + join(missing) +
                                " (the simulator builds the robot from its shapes: section)");
  }
  const std::optional<Eigen::Vector3d> half = trunk_box_half_size(desc);
  x << "    <body name=\"trunk\" pos=\"" << vec(trunk_pos) << "\" quat=\"" << quat(trunk_quat)
    << "\">\n";
  x << "      <freejoint name=\"root\"/>\n";
  x << "      "
    << inertial(desc.body_masses, Eigen::Vector3d::Zero(), o.inertia_radius_m,
                half ? &*half : nullptr)
    << "\n";
  x << shape_geoms(desc, std::nullopt, Eigen::Vector3d::Zero(), o, "      ");
  for (const LegSpec& leg : desc.legs) {
    const auto& j = leg.joints;
    x << "      <body name=\"" << joint_name(j[0].id) << "\" pos=\"" << vec(j[0].point_m)
      << "\">\n";
    x << "        " << joint_xml(j[0], o) << "\n";
    x << "        " << inertial(j[0].masses, j[0].point_m, o.inertia_radius_m) << "\n";
    x << shape_geoms(desc, j[0].id, j[0].point_m, o, "        ");
    x << "        <body name=\"" << joint_name(j[1].id) << "\" pos=\""
      << vec(j[1].point_m - j[0].point_m) << "\">\n";
    x << "          " << joint_xml(j[1], o) << "\n";
    x << "          " << inertial(j[1].masses, j[1].point_m, o.inertia_radius_m) << "\n";
    x << shape_geoms(desc, j[1].id, j[1].point_m, o, "          ");
    x << "          <body name=\"" << joint_name(j[2].id) << "\" pos=\""
      << vec(j[2].point_m - j[1].point_m) << "\">\n";
    x << "            " << joint_xml(j[2], o) << "\n";
    x << "            " << inertial(j[2].masses, j[2].point_m, o.inertia_radius_m) << "\n";
    x << shape_geoms(desc, j[2].id, j[2].point_m, o, "            ");
    x << "          </body>\n        </body>\n      </body>\n";
  }
  const auto& h = desc.head.joints;
  x << "      <body name=\"" << joint_name(h[0].id) << "\" pos=\"" << vec(h[0].point_m) << "\">\n";
  x << "        " << joint_xml(h[0], o) << "\n";
  x << "        " << inertial(h[0].masses, h[0].point_m, o.inertia_radius_m) << "\n";
  x << shape_geoms(desc, h[0].id, h[0].point_m, o, "        ");
  x << "        <body name=\"" << joint_name(h[1].id) << "\" pos=\""
    << vec(h[1].point_m - h[0].point_m) << "\">\n";
  x << "          " << joint_xml(h[1], o) << "\n";
  x << "          " << inertial(h[1].masses, h[1].point_m, o.inertia_radius_m) << "\n";
  x << shape_geoms(desc, h[1].id, h[1].point_m, o, "          ");
  x << "          <body name=\"" << joint_name(h[2].id) << "\" pos=\""
    << vec(h[2].point_m - h[1].point_m) << "\">\n";
  x << "            " << joint_xml(h[2], o) << "\n";
  x << "            " << inertial(h[2].masses, h[2].point_m, o.inertia_radius_m) << "\n";
  x << shape_geoms(desc, h[2].id, h[2].point_m, o, "            ");
  const Eigen::Vector3d lens = desc.head.camera_position_m - h[2].point_m;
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

}  // namespace pawprint::sim
