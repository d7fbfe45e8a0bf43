// SPDX-License-Identifier: Apache-2.0
// The supervisor's floor survey (the origin report's way of building correspondence matrices,
// docs/background.md §8): the
// robot stands still at one posture and head pose while the supervisor moves a small mark over
// the floor; each rendered frame tells which pixel sees it. Used by `pawprint build-lut` (tables),
// `pawprint calibrate` (intrinsics) and `pawprint map-accuracy` (ground truth).
//
// The survey's world keeps the given world's floor and lighting; its marks and distractors are
// replaced by red survey discs of a few sizes (the one used is sized to ≈ 5 pixels across at its
// distance) and one `target` mark (the given world's first mark, or a 4 cm red square) for
// detectors in the loop. A disc's pixel is the centroid of the pixels that differ from the frame
// rendered without it, so it does not depend on colour thresholds or on the floor's colour.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/image.hpp"
#include "pawprint/core/mark_model.hpp"
#include "pawprint/core/types.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/sim/simulator.hpp"
#include "pawprint/sim/world.hpp"

namespace pawprint::sim {

/// One observation of a survey disc.
/// Accuracy of a mapper against the supervisor's ground truth (`pawprint map-accuracy`).
struct ErrorStats {
  int count = 0;
  double median_m = 0.0, p95_m = 0.0, max_m = 0.0;
};
struct AccuracyReport {
  int placed = 0;              ///< marks placed (each seen whole by the camera)
  ErrorStats true_pixel;       ///< (a) the mark centre's projection → mapper
  ErrorStats true_pixel_near;  ///< the same within near_m of the nearer shoulder
  ErrorStats detected;         ///< (b) rendered image → detector → mapper
  ErrorStats detected_near;
  int not_mapped_true = 0;      ///< true pixel, mapper status not ok
  int not_detected = 0;         ///< no detection in the rendered image
  int not_mapped_detected = 0;  ///< detected, mapper status not ok
  /// With a mark model: the floor check (pawprint/runtime/floor_check.hpp) of the first detection
  /// of each placed mark, after the self-occlusion check.
  int floor_checked = 0;
  int floor_whole = 0;      ///< judged the whole mark
  int floor_plausible = 0;  ///< not rejected (whole, or partly hidden, or not judged)
  std::vector<std::string> floor_rejections;  ///< why, for each rejected one
  ErrorStats floor_elongation;  ///< of the marks judged from their outline (values, not metres)
  ErrorStats floor_size_error;  ///< |size on the floor − the model's size|, metres
  /// |median hue − the colour class's hue| of the marks whose colour was judged (degrees, not
  /// metres): how far the rendered marks lie inside the class's tolerance.
  ErrorStats floor_hue_offset;
};
struct AccuracyOptions {
  int samples = 200;
  std::uint64_t seed = 1;
  double range_m = 0.40;  ///< marks within this floor distance of the nearer front shoulder
  double near_m = 0.25;   ///< the "near" statistics
  const MarkModel* mark = nullptr;  ///< set: measure the floor check too
};

struct SurveySample {
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();  ///< centroid of the disc's pixels
  /// Body frame: where the ray through the disc's top-face centre meets the floor plane (the disc
  /// is 1 mm thick: this is the floor point that pixel sees).
  Eigen::Vector3d floor_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d mark_centre_m = Eigen::Vector3d::Zero();  ///< body frame, on the floor
  int pixel_count = 0;
  double diameter_m = 0.0;
};

class FloorSurvey {
 public:
  /// The robot stands (teleported, no physics) in `joints` at the world's start position.
  FloorSurvey(std::shared_ptr<const RobotModel> robot, const World& world,
              const JointVector& joints);

  Simulator& simulator() { return *sim_; }
  const JointVector& joints() const { return joints_; }
  /// The view as the supervisor measures it: the simulated camera pose in the body frame and
  /// the world's floor (z = 0) in the body frame; head = the joints' head angles.
  const ViewGeometry& view() const { return view_; }
  double body_height_m() const;

  /// Places a survey disc centred on the floor below body-frame (x, y), renders, and returns the
  /// observation; nullopt if the disc is not seen whole (outside or at the border of the image,
  /// hidden, or fewer than 3 pixels).
  std::optional<SurveySample> observe(const Eigen::Vector2d& floor_xy_m);

  /// Places the `target` mark centred on the floor below body-frame (x, y) with `yaw_rad` (body
  /// frame) and renders the head view (RGB8). The other marks are out of sight.
  Image render_target(const Eigen::Vector2d& floor_xy_m, double yaw_rad);
  /// The target mark's centre in the body frame, on the floor, and its top-face centre.
  Eigen::Vector3d target_centre_m() const;
  Eigen::Vector3d target_top_m() const;
  /// Side (square) or diameter (disc) of the target mark.
  double target_size_m() const { return sim_->world().marks.back().size_m; }

  /// The intrinsics the simulator renders with (MuJoCo: square pixels from the vertical field of
  /// view, principal point at the image centre), pixel-centre convention.
  PinholeIntrinsics rendered_intrinsics() const;

  /// Floor points (body x, y) seen by a grid of pixels every `step_px`, according to the robot
  /// description's nominal camera model (it only chooses where the supervisor puts the disc;
  /// the pixel is measured), within `max_range_m` of the body origin's floor point.
  std::vector<Eigen::Vector2d> pixel_grid_targets(double step_px, double max_range_m) const;

 private:
  Eigen::Vector3d to_body(const Eigen::Vector3d& world) const;
  Eigen::Vector2d to_world_xy(const Eigen::Vector2d& body_xy) const;
  void park_all();

  std::shared_ptr<const RobotModel> robot_;
  std::unique_ptr<Simulator> sim_;
  JointVector joints_{};
  ViewGeometry view_;
  Pose body_;
  Image background_;
  std::vector<std::pair<double, std::string>> discs_;  ///< diameter, mark name; ascending
};

}  // namespace pawprint::sim

namespace pawprint {
class Detector;
class FloorMapper;
}  // namespace pawprint

namespace pawprint::sim {
/// Places the target mark uniformly at random (position and yaw) over the floor within
/// options.range_m of the nearer front shoulder (J1 anchor) where the camera sees it whole (its
/// bounding circle inside the image), and
/// compares the mapper's floor point with the mark's true centre: (a) for the true pixel (the
/// centre projected with rendered_intrinsics()), (b) for the detector's best detection in the
/// rendered frame (skipped when `detector` is null). The mapper gets the view the robot computes
/// (kinematics of the survey's joints). Errors are distances in metres.
AccuracyReport measure_accuracy(FloorSurvey& survey, const FloorMapper& mapper, Detector* detector,
                                const AccuracyOptions& options);
}  // namespace pawprint::sim
