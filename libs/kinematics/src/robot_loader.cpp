// SPDX-License-Identifier: Apache-2.0
// configs/robots/*.yaml → RobotDescription → RobotModel. Every value is read through ConfigNode so
// each problem names FILE:LINE:COL and the key path; unknown keys are errors; reading goes on
// after an error so that one pass reports all of them.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pawprint/core/config_node.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace pawprint {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;

std::string fmt(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::optional<Eigen::Vector3d> read_vec3(const ConfigNode& n) {
  auto v = n.as_numbers(3);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<Eigen::Vector3d> read_unit(const ConfigNode& n) {
  auto v = read_vec3(n);
  if (!v) return std::nullopt;
  const double norm = v->norm();
  if (!(std::abs(norm - 1.0) <= 1e-6)) {
    n.error("expected a unit vector, got one of length " + fmt(norm));
    return std::nullopt;
  }
  return *v / norm;
}

std::optional<double> read_positive(const ConfigNode& n) {
  auto v = n.as_number();
  if (!v) return std::nullopt;
  if (!(*v > 0.0) || !std::isfinite(*v)) {
    n.error("expected a number > 0, got " + fmt(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<JointLimits> read_limits_deg(const ConfigNode& n) {
  auto v = n.as_numbers(2);
  if (!v) return std::nullopt;
  if (!((*v)[0] < (*v)[1])) {
    n.error("expected [min, max] with min < max, got [" + fmt((*v)[0]) + ", " + fmt((*v)[1]) + "]");
    return std::nullopt;
  }
  return JointLimits{(*v)[0] * kDeg, (*v)[1] * kDeg};
}

// A list of {name, mass_kg, com_mm}; com_mm is relative to `origin`.
std::vector<PointMass> read_masses(const ConfigNode& n, const Eigen::Vector3d& origin) {
  std::vector<PointMass> out;
  if (!n.present()) return out;
  if (!n.is_sequence()) {
    n.error("expected a list of {name, mass_kg, com_mm}");
    return out;
  }
  for (const ConfigNode& e : n.elements()) {
    if (!e.expect_map()) continue;
    e.check_keys({"name", "mass_kg", "com_mm"});
    PointMass m;
    bool ok = e.require("name") & e.require("mass_kg") & e.require("com_mm");
    if (auto name = e["name"]; name.present()) {
      if (auto s = name.as_string()) m.name = *s;
    }
    if (auto mass = e["mass_kg"]; mass.present()) {
      if (auto v = read_positive(mass))
        m.mass_kg = *v;
      else
        ok = false;
    }
    if (auto com = e["com_mm"]; com.present()) {
      if (auto v = read_vec3(com))
        m.com_m = origin + *v * kMm;
      else
        ok = false;
    }
    if (ok) out.push_back(m);
  }
  return out;
}

// One joint entry; `parent_point` is where offset_mm starts.
void read_joint(const ConfigNode& n, JointSpec& j, const Eigen::Vector3d& parent_point) {
  if (!n.expect_map()) return;
  n.check_keys({"offset_mm", "axis", "limits_deg", "max_speed_rad_s", "masses"});
  n.require("offset_mm");
  n.require("axis");
  n.require("limits_deg");
  n.require("max_speed_rad_s");
  j.point_m = parent_point;
  if (auto o = n["offset_mm"]; o.present()) {
    if (auto v = read_vec3(o)) j.point_m = parent_point + *v * kMm;
  }
  if (auto a = n["axis"]; a.present()) {
    if (auto v = read_unit(a)) j.axis = *v;
  }
  if (auto l = n["limits_deg"]; l.present()) {
    if (auto v = read_limits_deg(l)) j.limits = *v;
  }
  if (auto s = n["max_speed_rad_s"]; s.present()) {
    if (auto v = read_positive(s)) j.max_speed_rad_s = *v;
  }
  j.masses = read_masses(n["masses"], j.point_m);
}

// Distance between two axis lines (for the "J1 and J2 must intersect" check).
double line_distance(const JointSpec& a, const JointSpec& b) {
  const Eigen::Vector3d n = a.axis.cross(b.axis);
  const Eigen::Vector3d d = b.point_m - a.point_m;
  if (n.norm() < 1e-9) return (d - a.axis * a.axis.dot(d)).norm();
  return std::abs(d.dot(n)) / n.norm();
}

void read_leg(const ConfigNode& n, LegSpec& leg) {
  if (!n.expect_map()) return;
  n.check_keys({"j1", "j2", "j3", "ball"});
  const char* names[3] = {"j1", "j2", "j3"};
  Eigen::Vector3d parent = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (n.require(names[k])) read_joint(n[names[k]], leg.joints[k], parent);
    parent = leg.joints[k].point_m;
  }
  if (line_distance(leg.joints[0], leg.joints[1]) > 1e-9) {
    n["j2"].error("the j1 and j2 axes must intersect (the exact IK needs it); they pass " +
                  fmt(line_distance(leg.joints[0], leg.joints[1]) / kMm) + " mm apart");
  }
  if (!n.require("ball")) return;
  const ConfigNode ball = n["ball"];
  if (!ball.expect_map()) return;
  ball.check_keys({"length_mm", "angle_deg"});
  ball.require("length_mm");
  ball.require("angle_deg");
  double length = 0.0, angle = 0.0;
  if (auto l = ball["length_mm"]; l.present()) {
    if (auto v = read_positive(l)) length = *v * kMm;
  }
  if (auto a = ball["angle_deg"]; a.present()) {
    if (auto v = a.as_number()) angle = *v * kDeg;
  }
  // Straight down from the knee axis point, turned about the knee axis.
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  leg.ball_centre_m =
      leg.joints[2].point_m + length * (Eigen::AngleAxisd(angle, leg.joints[2].axis) * down);
}

void read_head(const ConfigNode& n, HeadSpec& head) {
  if (!n.expect_map()) return;
  n.check_keys({"tilt", "pan", "nod", "camera"});
  const char* names[3] = {"tilt", "pan", "nod"};
  Eigen::Vector3d parent = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (n.require(names[k])) read_joint(n[names[k]], head.joints[k], parent);
    parent = head.joints[k].point_m;
  }
  if (!n.require("camera")) return;
  const ConfigNode cam = n["camera"];
  if (!cam.expect_map()) return;
  cam.check_keys({"offset_mm", "right", "down", "optical_axis"});
  for (const char* key : {"offset_mm", "right", "down", "optical_axis"}) cam.require(key);
  if (auto o = cam["offset_mm"]; o.present()) {
    if (auto v = read_vec3(o)) head.camera_position_m = head.joints[2].point_m + *v * kMm;
  }
  std::optional<Eigen::Vector3d> cols[3];
  const char* axis_keys[3] = {"right", "down", "optical_axis"};
  bool ok = true;
  for (int k = 0; k < 3; ++k) {
    if (auto a = cam[axis_keys[k]]; a.present()) cols[k] = read_unit(a);
    ok = ok && cols[k].has_value();
  }
  if (!ok) return;
  Eigen::Matrix3d axes;
  axes << *cols[0], *cols[1], *cols[2];
  if ((axes.transpose() * axes - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      axes.determinant() < 0.0) {
    cam.error(
        "right, down and optical_axis must be orthogonal and right-handed "
        "(right × down = optical_axis)");
    return;
  }
  head.camera_axes = axes;
}

std::optional<int> read_pixels(const ConfigNode& n) {
  auto v = n.as_int();
  if (!v) return std::nullopt;
  if (*v <= 0 || *v > 100000) {
    n.error("expected a positive pixel count, got " + std::to_string(*v));
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

void read_camera(const ConfigNode& n, CameraSpec& cam) {
  if (!n.expect_map()) return;
  n.check_keys({"width_px", "height_px", "horizontal_fov_deg", "vertical_fov_deg", "intrinsics",
                "calibrated"});
  for (const char* key : {"width_px", "height_px", "horizontal_fov_deg", "vertical_fov_deg"}) {
    n.require(key);
  }
  if (auto v = n["width_px"]; v.present()) cam.width_px = read_pixels(v).value_or(0);
  if (auto v = n["height_px"]; v.present()) cam.height_px = read_pixels(v).value_or(0);
  for (const char* key : {"horizontal_fov_deg", "vertical_fov_deg"}) {
    const ConfigNode f = n[key];
    if (!f.present()) continue;
    auto v = f.as_number();
    if (!v) continue;
    if (!(*v > 0.0 && *v < 180.0)) {
      f.error("expected an angle in (0, 180) degrees, got " + fmt(*v));
      continue;
    }
    (std::string(key) == "horizontal_fov_deg" ? cam.horizontal_fov_rad : cam.vertical_fov_rad) =
        *v * kDeg;
  }
  PinholeIntrinsics& fov = cam.from_fov;
  fov.width_px = cam.width_px;
  fov.height_px = cam.height_px;
  if (cam.horizontal_fov_rad > 0.0)
    fov.fx_px = 0.5 * cam.width_px / std::tan(0.5 * cam.horizontal_fov_rad);
  if (cam.vertical_fov_rad > 0.0)
    fov.fy_px = 0.5 * cam.height_px / std::tan(0.5 * cam.vertical_fov_rad);
  // Pixel centres are at integer coordinates (core/image.hpp), so the image centre is (W−1)/2.
  fov.cx_px = 0.5 * (cam.width_px - 1);
  fov.cy_px = 0.5 * (cam.height_px - 1);

  if (const ConfigNode c = n["calibrated"]; c.present() && c.expect_map()) {
    c.check_keys({"fx_px", "fy_px", "cx_px", "cy_px", "distortion"});
    PinholeIntrinsics k;
    k.width_px = cam.width_px;
    k.height_px = cam.height_px;
    bool ok = true;
    for (const char* key : {"fx_px", "fy_px", "cx_px", "cy_px"}) {
      if (!c.require(key)) {
        ok = false;
        continue;
      }
      auto v = c[key].as_number();
      if (!v) {
        ok = false;
        continue;
      }
      const std::string s(key);
      (s == "fx_px" ? k.fx_px : s == "fy_px" ? k.fy_px : s == "cx_px" ? k.cx_px : k.cy_px) = *v;
    }
    if (ok && (!(k.fx_px > 0.0) || !(k.fy_px > 0.0))) {
      c.error("the focal lengths must be > 0");
      ok = false;
    }
    if (auto d = c["distortion"]; d.present()) {
      if (auto v = d.as_numbers(5)) {
        for (int i = 0; i < 5; ++i) k.distortion[i] = (*v)[i];
      }
    }
    if (ok) cam.calibrated = k;
  }
  if (const ConfigNode which = n["intrinsics"]; which.present()) {
    if (auto s = which.as_string()) {
      if (*s == "calibrated") {
        cam.use_calibrated = true;
        if (!n["calibrated"].present()) which.error("'calibrated' needs a calibrated: block");
      } else if (*s != "fov") {
        which.error("expected one of fov, calibrated, got '" + *s + "'");
      }
    }
  }
}

std::vector<std::string> all_joint_names() {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    out.emplace_back(joint_name(static_cast<JointId>(i)));
  }
  return out;
}

void read_other_joints(const ConfigNode& n, RobotDescription& d) {
  if (!n.expect_map()) return;
  n.check_keys({"tail_tilt", "tail_pan", "mouth"}, "joint");
  for (const JointId id : {JointId::tail_tilt, JointId::tail_pan, JointId::mouth}) {
    const std::string key(joint_name(id));
    if (!n.require(key)) continue;
    const ConfigNode j = n[key];
    if (!j.expect_map()) continue;
    j.check_keys({"limits_deg", "max_speed_rad_s"});
    OtherJointSpec spec;
    bool ok = j.require("limits_deg") & j.require("max_speed_rad_s");
    if (auto l = j["limits_deg"]; l.present()) {
      if (auto v = read_limits_deg(l))
        spec.limits = *v;
      else
        ok = false;
    }
    if (auto s = j["max_speed_rad_s"]; s.present()) {
      if (auto v = read_positive(s))
        spec.max_speed_rad_s = *v;
      else
        ok = false;
    }
    if (ok) d.other_joints[id] = spec;
  }
}

const JointLimits* limits_of(const RobotDescription& d, JointId id) {
  switch (id) {
    case JointId::head_tilt:
      return &d.head.joints[0].limits;
    case JointId::head_pan:
      return &d.head.joints[1].limits;
    case JointId::head_nod:
      return &d.head.joints[2].limits;
    case JointId::tail_tilt:
    case JointId::tail_pan:
    case JointId::mouth: {
      auto found = d.other_joints.find(id);
      return found == d.other_joints.end() ? nullptr : &found->second.limits;
    }
    case JointId::count:
      return nullptr;
    default: {
      const std::size_t k = index_of(id) - index_of(JointId::lf_j1);
      return &d.legs[k / 3].joints[k % 3].limits;
    }
  }
}

void read_postures(const ConfigNode& n, RobotDescription& d) {
  if (!n.expect_map()) return;
  const std::vector<std::string> names = all_joint_names();
  for (const auto& [name, p] : n.entries()) {
    if (!p.expect_map()) continue;
    p.check_keys({"joints_deg", "joints_rad"});
    const bool deg = p["joints_deg"].present();
    const bool rad = p["joints_rad"].present();
    if (deg == rad) {
      p.error("give exactly one of joints_deg, joints_rad");
      continue;
    }
    JointVector q{};
    // Joints not given are 0, or the nearest limit when 0 is outside it (tail tilt, mouth).
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (const JointLimits* l = limits_of(d, static_cast<JointId>(i));
          l && l->min_rad < l->max_rad) {
        q[i] = l->clamp(0.0);
      }
    }
    const ConfigNode joints = p[deg ? "joints_deg" : "joints_rad"];
    if (!joints.expect_map()) continue;
    joints.check_keys(names, "joint");
    bool ok = true;
    for (const auto& [joint, value] : joints.entries()) {
      auto id = joint_from_name(joint);
      if (!id) {
        ok = false;
        continue;
      }
      auto v = value.as_number();
      if (!v) {
        ok = false;
        continue;
      }
      const double angle = *v * (deg ? kDeg : 1.0);
      const JointLimits* l = limits_of(d, *id);
      if (l && l->min_rad < l->max_rad && !l->contains(angle, 1e-12)) {
        value.error("outside the joint limits [" + fmt(l->min_rad / kDeg) + ", " +
                    fmt(l->max_rad / kDeg) + "] deg");
        ok = false;
      }
      q[index_of(*id)] = angle;
    }
    if (ok) d.postures[name] = q;
  }
}

// `shapes:` — a list of link shapes. Every problem is reported; a bad entry is left out.
void read_shapes(const ConfigNode& n, RobotDescription& d) {
  if (!n.is_sequence()) {
    n.error("expected a list of shapes ({name, link, kind, ...})");
    return;
  }
  std::vector<std::string> links = {"trunk"};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const JointId id = static_cast<JointId>(i);
    if (id == JointId::tail_tilt || id == JointId::tail_pan || id == JointId::mouth) continue;
    links.emplace_back(joint_name(id));
  }
  std::map<std::string, std::string> seen;  // name → where it was first given
  for (const ConfigNode& e : n.elements()) {
    if (!e.expect_map()) continue;
    e.check_keys({"name", "link", "kind", "centre_mm", "from_mm", "to_mm", "radius_mm",
                  "half_size_mm", "collides", "rgba"});
    LinkShape shape;
    bool ok = e.require("name") & e.require("link") & e.require("kind");
    if (const ConfigNode name = e["name"]; name.present()) {
      if (auto v = name.as_string()) {
        shape.name = *v;
        const std::string here =
            name.file() + ":" + std::to_string(name.line()) + ":" + std::to_string(name.column());
        if (auto [it, fresh] = seen.emplace(*v, here); !fresh) {
          name.error("duplicate shape name '" + *v + "' (first given at " + it->second +
                     "); shape names are unique");
          ok = false;
        }
      } else {
        ok = false;
      }
    }
    if (const ConfigNode link = e["link"]; link.present()) {
      if (auto v = link.as_string()) {
        if (*v == "trunk") {
          shape.link = std::nullopt;
        } else if (auto id = joint_from_name(*v);
                   id && std::find(links.begin(), links.end(), *v) != links.end()) {
          shape.link = *id;
        } else {
          link.error("unknown link '" + *v + "'; expected trunk or a leg or head joint (" +
                     join(links) + ")");
          ok = false;
        }
      } else {
        ok = false;
      }
    }
    std::vector<std::string> needs;
    if (const ConfigNode kind = e["kind"]; kind.present()) {
      if (auto v = kind.as_string()) {
        if (*v == "sphere") {
          shape.kind = ShapeKind::sphere;
          needs = {"centre_mm", "radius_mm"};
        } else if (*v == "capsule") {
          shape.kind = ShapeKind::capsule;
          needs = {"from_mm", "to_mm", "radius_mm"};
        } else if (*v == "box") {
          shape.kind = ShapeKind::box;
          needs = {"centre_mm", "half_size_mm"};
        } else {
          kind.error("expected one of sphere, capsule, box, got '" + *v + "'");
          ok = false;
        }
      } else {
        ok = false;
      }
    }
    if (!needs.empty()) {
      for (const std::string& key : needs) ok = e.require(key) && ok;
      for (const char* key : {"centre_mm", "from_mm", "to_mm", "radius_mm", "half_size_mm"}) {
        if (e[key].present() && std::find(needs.begin(), needs.end(), key) == needs.end()) {
          e[key].error(std::string("a ") + shape_kind_name(shape.kind) + " takes " +
                       join(needs) + ", not " + key);
          ok = false;
        }
      }
    }
    auto point = [&](const char* key, Eigen::Vector3d& out) {
      if (const ConfigNode p = e[key]; p.present()) {
        if (auto v = read_vec3(p); v && v->allFinite())
          out = *v * kMm;
        else
          ok = false;
      }
    };
    point("centre_mm", shape.a_m);
    point("from_mm", shape.a_m);
    point("to_mm", shape.b_m);
    if (const ConfigNode r = e["radius_mm"]; r.present()) {
      if (auto v = read_positive(r))
        shape.radius_m = *v * kMm;
      else
        ok = false;
    }
    if (const ConfigNode h = e["half_size_mm"]; h.present()) {
      if (auto v = read_vec3(h)) {
        if (!(v->minCoeff() > 0.0) || !v->allFinite()) {
          h.error("expected three half sizes > 0, got [" + fmt(v->x()) + ", " + fmt(v->y()) +
                  ", " + fmt(v->z()) + "]");
          ok = false;
        } else {
          shape.half_size_m = *v * kMm;
        }
      } else {
        ok = false;
      }
    }
    if (ok && shape.kind == ShapeKind::capsule && (shape.b_m - shape.a_m).norm() < 1e-9) {
      e["to_mm"].error("a capsule's from_mm and to_mm must differ (use a sphere)");
      ok = false;
    }
    if (const ConfigNode c = e["collides"]; c.present()) {
      if (auto v = c.as_bool())
        shape.collides = *v;
      else
        ok = false;
    }
    if (const ConfigNode c = e["rgba"]; c.present()) {
      if (auto v = c.as_numbers(4)) {
        bool in_range = true;
        for (int i = 0; i < 4; ++i) in_range = in_range && (*v)[i] >= 0.0 && (*v)[i] <= 1.0;
        if (!in_range) {
          c.error("expected four numbers in [0, 1] (red, green, blue, alpha)");
          ok = false;
        } else {
          for (int i = 0; i < 4; ++i) shape.rgba[i] = (*v)[i];
        }
      } else {
        ok = false;
      }
    }
    if (ok) d.shapes.push_back(shape);
  }
}

std::shared_ptr<const RobotModel> read_model(const ConfigNode& root, Diagnostics& diagnostics,
                                             const std::filesystem::path& source) {
  const std::size_t errors_before = diagnostics.error_count();
  if (!root.expect_map()) return nullptr;
  root.entries();  // duplicate keys
  root.check_keys({"schema_version", "name", "ball_radius_mm", "legs", "head", "camera", "body",
                   "other_joints", "postures", "default_posture", "shapes"});
  for (const char* key :
       {"schema_version", "name", "ball_radius_mm", "legs", "head", "camera", "other_joints"}) {
    root.require(key);
  }
  RobotDescription d;
  d.source = source;
  if (auto v = root["schema_version"]; v.present()) {
    if (auto n = v.as_int(); n && *n != 1) {
      v.error("unsupported schema_version " + std::to_string(*n) + "; this pawprint reads 1");
    }
  }
  if (auto v = root["name"]; v.present()) d.name = v.as_string().value_or("");
  if (auto v = root["ball_radius_mm"]; v.present()) {
    if (auto r = v.as_number()) {
      if (*r < 0.0) v.error("expected a radius >= 0, got " + fmt(*r));
      d.ball_radius_m = *r * kMm;
    }
  }
  if (const ConfigNode legs = root["legs"]; legs.present() && legs.expect_map()) {
    legs.entries();
    legs.check_keys({"LF", "RF", "LH", "RH"}, "leg");
    for (const Leg leg : kAllLegs) {
      const std::string key(leg_name(leg));
      LegSpec& spec = d.legs[static_cast<std::size_t>(leg)];
      spec.leg = leg;
      if (legs.require(key)) read_leg(legs[key], spec);
    }
  }
  if (const ConfigNode head = root["head"]; head.present()) read_head(head, d.head);
  if (const ConfigNode camera = root["camera"]; camera.present()) read_camera(camera, d.camera);
  if (const ConfigNode body = root["body"]; body.present() && body.expect_map()) {
    body.check_keys({"masses"});
    d.body_masses = read_masses(body["masses"], Eigen::Vector3d::Zero());
  }
  if (const ConfigNode other = root["other_joints"]; other.present()) read_other_joints(other, d);
  if (const ConfigNode postures = root["postures"]; postures.present()) read_postures(postures, d);
  if (const ConfigNode shapes = root["shapes"]; shapes.present()) read_shapes(shapes, d);
  if (const ConfigNode def = root["default_posture"]; def.present()) {
    if (auto s = def.as_string()) {
      if (d.postures.count(*s) == 0 && !root["postures"][*s].present()) {
        std::vector<std::string> known;
        for (const auto& [name, _] : d.postures) known.push_back(name);
        def.error("no posture '" + *s + "' under postures (known: " + join(known) + ")");
      }
      d.default_posture = *s;
    }
  }
  if (diagnostics.error_count() > errors_before) return nullptr;
  try {
    return std::make_shared<const RobotModel>(std::move(d));
  } catch (const std::invalid_argument& e) {
    root.error(e.what());
    return nullptr;
  }
}

}  // namespace

std::shared_ptr<const RobotModel> load_robot_model(const std::filesystem::path& file,
                                                   Diagnostics& diagnostics) {
  auto root = load_yaml_file(file, diagnostics);
  if (!root) return nullptr;
  return read_model(*root, diagnostics, file);
}

std::shared_ptr<const RobotModel> load_robot_model_or_throw(const std::filesystem::path& file) {
  Diagnostics diagnostics;
  auto model = load_robot_model(file, diagnostics);
  if (!model) throw ConfigError(std::move(diagnostics));
  return model;
}

std::shared_ptr<const RobotModel> load_robot_model_text(const std::string& text,
                                                        const std::string& file_label,
                                                        Diagnostics& diagnostics) {
  auto root = load_yaml_text(text, file_label, diagnostics);
  if (!root) return nullptr;
  return read_model(*root, diagnostics, file_label);
}

}  // namespace pawprint
