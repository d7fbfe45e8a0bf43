// SPDX-License-Identifier: Apache-2.0
// Generated test frames with their ground truth. A mark is drawn with OpenCV as a flat texture
// (a filled square or disc), then warpPerspective'd through the homography of a pinhole camera
// looking at the floor from 10–40 cm, 4× supersampled and area-averaged, so every pixel knows how
// much of it the mark covers (alpha). The ground-truth centre is the alpha-weighted centroid of
// the mark's visible image: the same quantity a detector estimates, taken from how the image was
// drawn and from nothing a detector computes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/image.hpp"
#include "pawprint/vision/color.hpp"

namespace pawprint::scenes {

enum class Shape { square, disc };
enum class Floor { grey, green, wood, checker, terracotta, red_carpet };
const char* shape_name(Shape shape);
const char* floor_name(Floor floor);

/// The ERS-7 camera at 208×160 as a pinhole: fx = fy from the 56.9° horizontal field of view,
/// principal point at the image centre (pixel centres at integers, so cx = 103.5).
struct Camera {
  int width = 208;
  int height = 160;
  double fx = 192.0;
  double fy = 192.0;
  double cx = 103.5;
  double cy = 79.5;
};

/// A flat square or disc on the floor.
struct FlatObject {
  Shape shape = Shape::square;
  double size_m = 0.03;        ///< side of the square, diameter of the disc
  double aspect = 1.0;         ///< squares only: the other side is size_m × aspect (a strip)
  double distance_m = 0.20;    ///< camera centre to the object's centre
  double depression_deg = 45;  ///< line of sight below the horizontal
  double yaw_deg = 0;          ///< rotation of the object about the floor normal
  Eigen::Vector2d at_px{103.5, 79.5};  ///< where the object's centre projects
  vision::Rgb colour{200, 30, 30};     ///< reflectance (the colour under light = 1)
};

/// A light source seen by the camera: a disc bright in every channel with a soft edge. Emissive,
/// so the light level does not dim it.
struct LightBlob {
  Eigen::Vector2d at_px{103.5, 79.5};
  double radius_px = 12;
  vision::Rgb colour{255, 255, 250};
};

struct SceneSpec {
  std::string name;
  std::string group;
  Floor floor = Floor::grey;
  double light = 1.0;        ///< multiplies every reflected colour (dim < 1 < bright), clipped
  double light_right = -1;   ///< if >= 0: the light level at the right edge (a linear ramp)
  int motion_blur_px = 0;    ///< horizontal box blur of this length (the head turning), 0 = none
  double noise_sigma = 3.0;  ///< Gaussian noise per channel, 8-bit units
  std::uint32_t seed = 1;
  std::vector<FlatObject> marks;        ///< red marks: each must be found
  std::vector<FlatObject> distractors;  ///< orange, pink...: must not be reported
  std::vector<LightBlob> lights;        ///< must not be reported
  Camera camera;
};

struct Truth {
  Shape shape = Shape::square;
  Eigen::Vector2d centre_px{0, 0};            ///< alpha-weighted centroid of the visible image
  Eigen::Vector2d projected_centre_px{0, 0};  ///< image of the object's physical centre
  double area_px = 0;                         ///< visible area (sum of alpha)
  double visible_fraction = 1;                ///< visible area / whole projected area
  Eigen::Matrix3d homography;                 ///< object plane (metres) → image pixels
};

struct Scene {
  SceneSpec spec;
  Image rgb;
  std::vector<Truth> truth;  ///< one per spec.marks, in the same order
};

/// Renders `spec`. Deterministic for a given spec (the noise comes from spec.seed).
Scene render(const SceneSpec& spec);

/// object plane (metres, centred on the object) → image pixels, for the camera and object pose.
Eigen::Matrix3d object_homography(const FlatObject& object, const Camera& camera);

/// Exact area centroid and area of a polygon (vertices in order).
Eigen::Vector2d polygon_centroid(const std::vector<Eigen::Vector2d>& polygon,
                                 double* area = nullptr);
/// The projected outline of an object: 4 corners for a square, `n` boundary points for a disc.
std::vector<Eigen::Vector2d> projected_outline(const FlatObject& object, const Camera& camera,
                                               int n = 720);

inline constexpr vision::Rgb kRed{200, 30, 30};
inline constexpr vision::Rgb kOrange{235, 130, 20};
inline constexpr vision::Rgb kPink{255, 105, 180};

/// The standard test set (about a hundred frames; see docs/detection.md for the list).
std::vector<SceneSpec> standard_scenes();
/// standard_scenes(), rendered once per process.
const std::vector<Scene>& standard_set();

}  // namespace pawprint::scenes
