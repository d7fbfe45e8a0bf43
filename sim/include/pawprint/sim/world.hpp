// SPDX-License-Identifier: Apache-2.0
// A simulator world (configs/worlds/*.yaml): floor, lighting, where the robot starts, marks and
// distractors. Read through ConfigNode, so every problem is FILE:LINE:COL and unknown keys are
// errors. World coordinates: x, y on the floor, z up, origin on the floor.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/diagnostics.hpp"

namespace pawprint::sim {

using Rgb = std::array<double, 3>;  ///< 0..1

enum class FloorKind { plain, carpet, wood, checker };
struct Floor {
  FloorKind kind = FloorKind::plain;
  Rgb colour{0.5, 0.5, 0.5};
  Rgb colour2{0.35, 0.35, 0.35};  ///< second colour of checker/wood/carpet
  double tile_m = 0.1;            ///< checker square / plank width / carpet grain
};

struct Lighting {
  Eigen::Vector3d direction{0.3, 0.2, -1.0};  ///< direction the light travels (world)
  double intensity = 0.8;                     ///< diffuse 0..1
  double ambient = 0.3;                       ///< 0..1
};

struct MarkPath {
  std::vector<Eigen::Vector2d> waypoints_m;  ///< visited in order from the mark's position
  double speed_m_s = 0.0;
  bool loop = true;  ///< back to the start after the last waypoint (else stop there)
};

enum class MarkShape { square, disc };
struct Mark {
  std::string name;
  MarkShape shape = MarkShape::square;
  double size_m = 0.04;  ///< side of the square or diameter of the disc
  Rgb colour{0.85, 0.1, 0.1};
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  std::optional<MarkPath> path;  ///< set: the mark moves along it
};

/// blob: a glowing flat spot (glare); ball, box: loose solid objects; patch: a flat coloured disc
/// on the floor (like a disc mark of another size); cup: a loose open cup standing on the floor
/// (a cylinder `size_m` across and 1.2 times as tall, its inside seen through the open top).
enum class DistractorKind { blob, ball, box, patch, cup, square_patch };
/// The world files' names of the distractor kinds ("blob", "ball", "box", "patch", "cup",
/// "square_patch"), in enum order.
const std::vector<std::pair<std::string, DistractorKind>>& distractor_kinds();
const std::string& distractor_kind_name(DistractorKind kind);
/// The radius of a distractor's footprint on the floor: a square patch's half diagonal, else half
/// its size (the sampling's clearances, the eval's wrong-target touches).
double distractor_radius_m(DistractorKind kind, double size_m);
struct Distractor {
  std::string name;
  DistractorKind kind = DistractorKind::ball;
  Rgb colour{1.0, 0.5, 0.0};
  double size_m = 0.05;  ///< diameter (blob, ball, patch, cup) or side (box, square_patch)
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

struct RobotStart {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  std::string posture;  ///< empty: the description's default posture
};

struct World {
  std::string name;
  std::filesystem::path source;
  Floor floor;
  Lighting lighting;
  RobotStart robot;
  std::vector<Mark> marks;
  std::vector<Distractor> distractors;
};

/// Reads and validates a world file; every error goes to `diagnostics`; nullopt if any.
std::optional<World> load_world(const std::filesystem::path& file, Diagnostics& diagnostics);
std::optional<World> load_world_text(const std::string& text, const std::string& file_label,
                                     Diagnostics& diagnostics);

/// The world with nothing in it but a plain grey floor and the robot at the origin.
World default_world();

}  // namespace pawprint::sim
