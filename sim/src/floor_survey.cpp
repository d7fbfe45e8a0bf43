// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/floor_survey.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <random>

#include "pawprint/core/detector.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/kinematics/stance.hpp"
#include "pawprint/runtime/floor_check.hpp"
#include "pawprint/runtime/self_occlusion.hpp"

namespace pawprint::sim {
namespace {

constexpr double kDiscPixels = 5.0;         // wanted disc diameter in the image
constexpr int kDifferenceThreshold = 30;    // sum over R, G, B of |frame − background|
const Eigen::Vector2d kParking(-5.0, 0.0);  // body frame: behind the robot, out of sight

}  // namespace

FloorSurvey::FloorSurvey(std::shared_ptr<const RobotModel> robot, const World& world,
                         const JointVector& joints)
    : robot_(std::move(robot)), joints_(joints) {
  World w = world;
  w.marks.clear();
  w.distractors.clear();
  for (double d : {0.004, 0.008, 0.016, 0.032}) {
    Mark m;
    m.name = "survey_" + std::to_string(static_cast<int>(std::lround(d * 1000))) + "mm";
    m.shape = MarkShape::disc;
    m.size_m = d;
    m.colour = {0.86, 0.08, 0.08};
    discs_.emplace_back(d, m.name);
    w.marks.push_back(m);
  }
  Mark target;
  if (!world.marks.empty()) {
    target = world.marks.front();
    target.path.reset();
  }
  target.name = "target";
  w.marks.push_back(target);
  SimOptions options;
  options.camera_rate_hz = 0.0;
  sim_ = std::make_unique<Simulator>(robot_, std::move(w), options);
  body_ = sim_->standing_pose(joints_);
  sim_->set_state(body_, joints_);
  body_ = sim_->body_pose();
  view_.head = head_angles(joints_);
  view_.camera = sim_->camera_in_body();
  view_.floor.normal = body_.rotation.transpose() * Eigen::Vector3d::UnitZ();
  view_.floor.offset_m = -body_.position_m.z();
  park_all();
  background_ = sim_->render_head();
}

double FloorSurvey::body_height_m() const { return body_.position_m.z(); }

Eigen::Vector3d FloorSurvey::to_body(const Eigen::Vector3d& world) const {
  return body_.rotation.transpose() * (world - body_.position_m);
}

Eigen::Vector2d FloorSurvey::to_world_xy(const Eigen::Vector2d& body_xy) const {
  // The floor point below body (x, y): on the floor plane, straight down along its normal.
  const FloorPlane& f = view_.floor;
  const double z =
      (f.offset_m - f.normal.x() * body_xy.x() - f.normal.y() * body_xy.y()) / f.normal.z();
  const Eigen::Vector3d w =
      body_.rotation * Eigen::Vector3d(body_xy.x(), body_xy.y(), z) + body_.position_m;
  return w.head<2>();
}

void FloorSurvey::park_all() {
  const Eigen::Vector2d away = to_world_xy(kParking);
  for (const auto& d : discs_) sim_->place_mark(d.second, away, 0.0);
  sim_->place_mark("target", away, 0.0);
}

std::optional<SurveySample> FloorSurvey::observe(const Eigen::Vector2d& floor_xy_m) {
  // Disc size for ≈ kDiscPixels across at its distance from the camera.
  const Eigen::Vector2d world_xy = to_world_xy(floor_xy_m);
  const Eigen::Vector3d centre_body = to_body({world_xy.x(), world_xy.y(), 0.0});
  const double distance = (centre_body - view_.camera.position_m).norm();
  const double f = robot_->camera().intrinsics().fy_px;
  const double wanted = kDiscPixels * distance / f;
  const auto* disc = &discs_.back();
  for (const auto& d : discs_) {
    if (d.first >= wanted) {
      disc = &d;
      break;
    }
  }
  sim_->place_mark(disc->second, world_xy, 0.0);
  const Image frame = sim_->render_head();
  const MarkTruth truth = sim_->mark(disc->second);
  sim_->place_mark(disc->second, to_world_xy(kParking), 0.0);

  double su = 0.0, sv = 0.0;
  int n = 0;
  bool at_border = false;
  for (int v = 0; v < frame.height; ++v) {
    const std::uint8_t* a = frame.row(v);
    const std::uint8_t* b = background_.row(v);
    for (int u = 0; u < frame.width; ++u) {
      const int diff = std::abs(a[3 * u] - b[3 * u]) + std::abs(a[3 * u + 1] - b[3 * u + 1]) +
                       std::abs(a[3 * u + 2] - b[3 * u + 2]);
      if (diff <= kDifferenceThreshold) continue;
      su += u;
      sv += v;
      ++n;
      if (u == 0 || v == 0 || u == frame.width - 1 || v == frame.height - 1) at_border = true;
    }
  }
  if (n < 3 || at_border) return std::nullopt;
  SurveySample s;
  s.pixel_px = {su / n, sv / n};
  s.pixel_count = n;
  s.diameter_m = disc->first;
  s.mark_centre_m = to_body({truth.position_m.x(), truth.position_m.y(), 0.0});
  // The disc is a 1 mm cylinder: its silhouette is the top face plus the side wall facing the
  // camera, whose centroid is the projection of the cylinder's centre at mid-height (measured: the
  // top-face centre projects 0.3-0.6 px away from the centroid, the mid-height centre < 0.1 px).
  // That ray, continued down to the floor plane, gives the floor point the pixel sees.
  const Eigen::Vector3d top =
      to_body({truth.position_m.x(), truth.position_m.y(), truth.top_z_m / 2.0});
  const Eigen::Vector3d c = view_.camera.position_m;
  const Eigen::Vector3d& nrm = view_.floor.normal;
  const double t = (view_.floor.offset_m - nrm.dot(c)) / nrm.dot(top - c);
  s.floor_m = c + t * (top - c);
  return s;
}

Image FloorSurvey::render_target(const Eigen::Vector2d& floor_xy_m, double yaw_rad) {
  // Body yaw about the floor normal ≈ world yaw plus the body's heading.
  const Eigen::Vector3d x_axis = body_.rotation.col(0);
  const double heading = std::atan2(x_axis.y(), x_axis.x());
  sim_->place_mark("target", to_world_xy(floor_xy_m), yaw_rad + heading);
  return sim_->render_head();
}

Eigen::Vector3d FloorSurvey::target_centre_m() const {
  const MarkTruth t = sim_->mark("target");
  return to_body({t.position_m.x(), t.position_m.y(), 0.0});
}

Eigen::Vector3d FloorSurvey::target_top_m() const {
  const MarkTruth t = sim_->mark("target");
  return to_body({t.position_m.x(), t.position_m.y(), t.top_z_m});
}

std::vector<Eigen::Vector2d> FloorSurvey::pixel_grid_targets(double step_px,
                                                             double max_range_m) const {
  const PinholeIntrinsics& k = robot_->camera().intrinsics();
  const ViewGeometry nominal = view_geometry(*robot_, joints_, view_.head);
  const Eigen::Vector3d& n = nominal.floor.normal;
  std::vector<Eigen::Vector2d> out;
  for (double v = step_px / 2; v < k.height_px; v += step_px) {
    for (double u = step_px / 2; u < k.width_px; u += step_px) {
      const Eigen::Vector3d ray = nominal.camera.axes * pixel_ray(k, {u, v});
      const double down = -n.dot(ray);
      if (down <= 1e-3) continue;
      const double t = (n.dot(nominal.camera.position_m) - nominal.floor.offset_m) / down;
      const Eigen::Vector3d p = nominal.camera.position_m + t * ray;
      if (p.head<2>().norm() > max_range_m) continue;
      out.push_back(p.head<2>());
    }
  }
  return out;
}

}  // namespace pawprint::sim

namespace pawprint::sim {

PinholeIntrinsics FloorSurvey::rendered_intrinsics() const {
  const CameraSpec& cam = robot_->camera();
  PinholeIntrinsics k;
  k.width_px = cam.width_px;
  k.height_px = cam.height_px;
  k.fy_px = (cam.height_px / 2.0) / std::tan(cam.vertical_fov_rad / 2.0);
  k.fx_px = k.fy_px;
  k.cx_px = (cam.width_px - 1) / 2.0;
  k.cy_px = (cam.height_px - 1) / 2.0;
  return k;
}

namespace {

ErrorStats stats(std::vector<double> e) {
  ErrorStats s;
  s.count = static_cast<int>(e.size());
  if (e.empty()) return s;
  std::sort(e.begin(), e.end());
  auto at = [&](double q) {
    return e[std::min(e.size() - 1, static_cast<std::size_t>(std::ceil(q * e.size())) - 1)];
  };
  s.median_m = e.size() % 2 ? e[e.size() / 2] : 0.5 * (e[e.size() / 2 - 1] + e[e.size() / 2]);
  s.p95_m = at(0.95);
  s.max_m = e.back();
  return s;
}

}  // namespace

AccuracyReport measure_accuracy(FloorSurvey& survey, const FloorMapper& mapper, Detector* detector,
                                const AccuracyOptions& options) {
  const RobotModel& robot = survey.simulator().robot();
  const ViewGeometry view = view_geometry(robot, survey.joints(), survey.view().head);
  const ViewGeometry& truth_view = survey.view();
  const PinholeIntrinsics k = survey.rendered_intrinsics();
  const FloorFrame floor = floor_frame(truth_view.floor);
  std::array<Eigen::Vector2d, 2> shoulders;
  for (int i = 0; i < 2; ++i) {
    shoulders[i] = floor.to_2d(robot.leg(i == 0 ? Leg::LF : Leg::RF).joints[0].point_m);
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = options.range_m;
  const double x0 = std::min(shoulders[0].x(), shoulders[1].x()) - r;
  const double x1 = std::max(shoulders[0].x(), shoulders[1].x()) + r;
  const double y0 = std::min(shoulders[0].y(), shoulders[1].y()) - r;
  const double y1 = std::max(shoulders[0].y(), shoulders[1].y()) + r;
  AccuracyReport report;
  std::vector<double> a, a_near, b, b_near, elongations, size_errors, hue_offsets;
  const double radius = survey.target_size_m() / std::sqrt(2.0);  // a square's half-diagonal
  const long max_draws = 200L * options.samples + 1000;
  // The scheduler's fallback for the floor check where the mapper does not map.
  const CameraModelMapper camera_model(robot.camera().intrinsics());
  for (long draw = 0; draw < max_draws && report.placed < options.samples; ++draw) {
    const Eigen::Vector2d p(x0 + (x1 - x0) * unit(rng), y0 + (y1 - y0) * unit(rng));
    const double yaw = 2.0 * M_PI * unit(rng);
    const double dist = std::min((p - shoulders[0]).norm(), (p - shoulders[1]).norm());
    if (dist > r) continue;
    const Eigen::Vector3d centre = floor.origin + floor.direction(p);
    // Seen whole: eight points of the mark's bounding circle project inside the image.
    bool whole = true;
    for (int i = 0; i < 8 && whole; ++i) {
      const double a = i * M_PI / 4;
      const Eigen::Vector3d q =
          centre + floor.direction(radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      const auto px =
          project(k, truth_view.camera.axes.transpose() * (q - truth_view.camera.position_m));
      whole = px && px->x() >= 0.5 && px->y() >= 0.5 && px->x() <= k.width_px - 1.5 &&
              px->y() <= k.height_px - 1.5;
    }
    if (!whole) continue;
    const Image frame = survey.render_target(centre.head<2>(), yaw);
    const Eigen::Vector3d truth = survey.target_centre_m();
    ++report.placed;
    const bool near = dist <= options.near_m;
    const auto tp =
        project(k, truth_view.camera.axes.transpose() * (truth - truth_view.camera.position_m));
    const FloorPoint fa = mapper.to_floor(*tp, view);
    if (fa.ok()) {
      const double e = (fa.point_m - truth).norm();
      a.push_back(e);
      if (near) a_near.push_back(e);
    } else {
      ++report.not_mapped_true;
    }
    if (detector == nullptr) continue;
    CameraFrame cf;
    cf.image = frame;
    cf.head = view.head;
    // With a mark model, detected and judged as the scheduler does.
    auto found = options.mark != nullptr
                     ? detect_with_self_occlusion(*detector, cf, robot, survey.joints())
                     : detector->detect(cf, nullptr);
    if (found.empty()) {
      ++report.not_detected;
      continue;
    }
    if (options.mark != nullptr) {
      Detection& d = found.front();
      check_on_floor(d, frame, mapper, view, *options.mark, &camera_model);
      ++report.floor_checked;
      report.floor_whole += d.floor.whole;
      report.floor_plausible += d.floor.plausible;
      if (!d.floor.plausible) report.floor_rejections.push_back(d.floor.why);
      if (d.floor.from_outline) elongations.push_back(d.floor.elongation);
      if (d.floor.whole) size_errors.push_back(std::fabs(d.floor.size_m - options.mark->size_m));
      if (const std::optional<double> hue = options.mark->hue_deg(); d.floor.color_judged && hue) {
        const double off = std::fmod(d.floor.hue_deg - *hue + 540.0, 360.0);
        hue_offsets.push_back(std::fabs(off - 180.0));
      }
    }
    const FloorPoint fb = mapper.to_floor(found.front().centre_px, view);
    if (!fb.ok()) {
      ++report.not_mapped_detected;
      continue;
    }
    const double e = (fb.point_m - truth).norm();
    b.push_back(e);
    if (near) b_near.push_back(e);
  }
  report.true_pixel = stats(a);
  report.true_pixel_near = stats(a_near);
  report.detected = stats(b);
  report.detected_near = stats(b_near);
  report.floor_elongation = stats(elongations);
  report.floor_size_error = stats(size_errors);
  report.floor_hue_offset = stats(hue_offsets);
  return report;
}

}  // namespace pawprint::sim
