// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/world.hpp"

#include <cmath>
#include <set>

#include "pawprint/core/config_node.hpp"

namespace pawprint::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::optional<double> number_in(const ConfigNode& n, double lo, double hi) {
  const auto v = n.as_number();
  if (!v) return std::nullopt;
  if (!(*v >= lo && *v <= hi)) {
    n.error("must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return std::nullopt;
  }
  return v;
}

/// A colour as [r, g, b] in 0..255.
void read_colour(const ConfigNode& n, Rgb& out) {
  if (!n.present()) return;
  const auto v = n.as_numbers(3);
  if (!v) return;
  for (int i = 0; i < 3; ++i) {
    if (!((*v)[i] >= 0.0 && (*v)[i] <= 255.0)) {
      n.error("colour components must be in [0, 255]");
      return;
    }
    out[i] = (*v)[i] / 255.0;
  }
}

void read_xy(const ConfigNode& n, Eigen::Vector2d& out) {
  if (!n.present()) return;
  const auto v = n.as_numbers(2);
  if (!v) return;
  if (std::fabs((*v)[0]) > 100.0 || std::fabs((*v)[1]) > 100.0) {
    n.error("positions must be within 100 m of the origin");
    return;
  }
  out = {(*v)[0], (*v)[1]};
}

template <typename E>
void read_choice(const ConfigNode& n, const std::vector<std::pair<std::string, E>>& options,
                 E& out) {
  if (!n.present()) return;
  const auto s = n.as_string();
  if (!s) return;
  std::vector<std::string> names;
  for (const auto& [name, value] : options) {
    if (name == *s) {
      out = value;
      return;
    }
    names.push_back(name);
  }
  n.error("'" + *s + "' is not one of " + join(names));
}

void read_floor(const ConfigNode& n, Floor& f) {
  if (!n.present() || !n.expect_map()) return;
  n.check_keys({"kind", "colour", "colour2", "tile_m"});
  read_choice<FloorKind>(n["kind"],
                         {{"plain", FloorKind::plain},
                          {"carpet", FloorKind::carpet},
                          {"wood", FloorKind::wood},
                          {"checker", FloorKind::checker}},
                         f.kind);
  read_colour(n["colour"], f.colour);
  read_colour(n["colour2"], f.colour2);
  if (n["tile_m"].present())
    if (auto v = number_in(n["tile_m"], 0.001, 10.0)) f.tile_m = *v;
}

void read_lighting(const ConfigNode& n, Lighting& l) {
  if (!n.present() || !n.expect_map()) return;
  n.check_keys({"preset", "direction", "intensity", "ambient"});
  // A preset first, so explicit keys refine it.
  if (n["preset"].present()) {
    if (auto s = n["preset"].as_string()) {
      if (*s == "bright") {
        l.intensity = 0.9;
        l.ambient = 0.35;
      } else if (*s == "dim") {
        l.intensity = 0.35;
        l.ambient = 0.12;
      } else {
        n["preset"].error("'" + *s + "' is not one of bright, dim");
      }
    }
  }
  if (n["direction"].present()) {
    if (auto v = n["direction"].as_numbers(3)) {
      const Eigen::Vector3d d((*v)[0], (*v)[1], (*v)[2]);
      if (d.norm() < 1e-6 || d.z() >= 0.0)
        n["direction"].error("the light must shine downwards (z < 0)");
      else
        l.direction = d.normalized();
    }
  }
  if (n["intensity"].present())
    if (auto v = number_in(n["intensity"], 0.0, 1.0)) l.intensity = *v;
  if (n["ambient"].present())
    if (auto v = number_in(n["ambient"], 0.0, 1.0)) l.ambient = *v;
}

void read_robot(const ConfigNode& n, RobotStart& r) {
  if (!n.present() || !n.expect_map()) return;
  n.check_keys({"position_m", "yaw_deg", "posture"});
  read_xy(n["position_m"], r.position_m);
  if (n["yaw_deg"].present())
    if (auto v = number_in(n["yaw_deg"], -360.0, 360.0)) r.yaw_rad = *v * kPi / 180.0;
  if (n["posture"].present())
    if (auto s = n["posture"].as_string()) r.posture = *s;
}

void read_path(const ConfigNode& n, MarkPath& p) {
  if (!n.expect_map()) return;
  n.check_keys({"waypoints_m", "speed_m_s", "loop"});
  if (n.require("waypoints_m") && n["waypoints_m"].is_sequence()) {
    for (const ConfigNode& w : n["waypoints_m"].elements()) {
      Eigen::Vector2d xy = Eigen::Vector2d::Zero();
      read_xy(w, xy);
      p.waypoints_m.push_back(xy);
    }
    if (p.waypoints_m.empty()) n["waypoints_m"].error("needs at least one waypoint");
  } else if (n["waypoints_m"].present()) {
    n["waypoints_m"].error("must be a list of [x, y] points");
  }
  if (n.require("speed_m_s"))
    if (auto v = number_in(n["speed_m_s"], 0.0, 10.0)) p.speed_m_s = *v;
  if (n["loop"].present())
    if (auto b = n["loop"].as_bool()) p.loop = *b;
}

void read_marks(const ConfigNode& n, std::vector<Mark>& marks, std::set<std::string>& names) {
  if (!n.present()) return;
  if (!n.is_sequence()) {
    n.error("must be a list of marks");
    return;
  }
  for (const ConfigNode& e : n.elements()) {
    if (!e.expect_map()) continue;
    e.check_keys({"name", "shape", "size_m", "colour", "position_m", "yaw_deg", "path"});
    Mark m;
    m.name = "mark" + std::to_string(marks.size());
    if (e["name"].present())
      if (auto s = e["name"].as_string()) m.name = *s;
    if (!names.insert(m.name).second) e["name"].error("duplicate name '" + m.name + "'");
    read_choice<MarkShape>(e["shape"], {{"square", MarkShape::square}, {"disc", MarkShape::disc}},
                           m.shape);
    if (e["size_m"].present())
      if (auto v = number_in(e["size_m"], 0.002, 1.0)) m.size_m = *v;
    read_colour(e["colour"], m.colour);
    if (e.require("position_m")) read_xy(e["position_m"], m.position_m);
    if (e["yaw_deg"].present())
      if (auto v = number_in(e["yaw_deg"], -360.0, 360.0)) m.yaw_rad = *v * kPi / 180.0;
    if (e["path"].present()) {
      MarkPath p;
      read_path(e["path"], p);
      m.path = p;
    }
    marks.push_back(m);
  }
}

void read_distractors(const ConfigNode& n, std::vector<Distractor>& out,
                      std::set<std::string>& names) {
  if (!n.present()) return;
  if (!n.is_sequence()) {
    n.error("must be a list of distractors");
    return;
  }
  for (const ConfigNode& e : n.elements()) {
    if (!e.expect_map()) continue;
    e.check_keys({"name", "kind", "colour", "size_m", "position_m"});
    Distractor d;
    d.name = "distractor" + std::to_string(out.size());
    if (e["name"].present())
      if (auto s = e["name"].as_string()) d.name = *s;
    if (!names.insert(d.name).second) e["name"].error("duplicate name '" + d.name + "'");
    read_choice(e["kind"], distractor_kinds(), d.kind);
    read_colour(e["colour"], d.colour);
    if (e["size_m"].present())
      if (auto v = number_in(e["size_m"], 0.005, 1.0)) d.size_m = *v;
    if (e.require("position_m")) read_xy(e["position_m"], d.position_m);
    out.push_back(d);
  }
}

std::optional<World> read_world(const ConfigNode& root) {
  Diagnostics& diagnostics = root.diagnostics();
  const std::size_t errors_before = diagnostics.error_count();
  World w = default_world();
  w.source = root.file();
  if (!root.expect_map()) return std::nullopt;
  root.check_keys({"schema_version", "name", "floor", "lighting", "robot", "marks", "distractors"});
  if (root.require("schema_version")) {
    if (auto v = root["schema_version"].as_int(); v && *v != 1)
      root["schema_version"].error("unsupported schema_version " + std::to_string(*v) +
                                   " (this build reads 1)");
  }
  if (root["name"].present())
    if (auto s = root["name"].as_string()) w.name = *s;
  read_floor(root["floor"], w.floor);
  read_lighting(root["lighting"], w.lighting);
  read_robot(root["robot"], w.robot);
  std::set<std::string> names;
  read_marks(root["marks"], w.marks, names);
  read_distractors(root["distractors"], w.distractors, names);
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return w;
}

}  // namespace

const std::vector<std::pair<std::string, DistractorKind>>& distractor_kinds() {
  static const std::vector<std::pair<std::string, DistractorKind>> kinds = {
      {"blob", DistractorKind::blob}, {"ball", DistractorKind::ball},
      {"box", DistractorKind::box},   {"patch", DistractorKind::patch},
      {"cup", DistractorKind::cup},   {"square_patch", DistractorKind::square_patch}};
  return kinds;
}

double distractor_radius_m(DistractorKind kind, double size_m) {
  return kind == DistractorKind::square_patch ? size_m * std::sqrt(0.5) : 0.5 * size_m;
}

const std::string& distractor_kind_name(DistractorKind kind) {
  return distractor_kinds()[static_cast<std::size_t>(kind)].first;
}

World default_world() {
  World w;
  w.name = "empty";
  return w;
}

std::optional<World> load_world(const std::filesystem::path& file, Diagnostics& diagnostics) {
  const auto root = load_yaml_file(file, diagnostics);
  if (!root) return std::nullopt;
  return read_world(*root);
}

std::optional<World> load_world_text(const std::string& text, const std::string& file_label,
                                     Diagnostics& diagnostics) {
  const auto root = load_yaml_text(text, file_label, diagnostics);
  if (!root) return std::nullopt;
  return read_world(*root);
}

}  // namespace pawprint::sim
