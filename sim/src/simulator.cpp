// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/simulator.hpp"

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
#include "pawprint/sim/mjcf.hpp"
#include "pawprint/sim/renderer.hpp"
#include "pawprint/vision/color.hpp"

namespace pawprint::sim {
namespace {

Eigen::Quaterniond yaw_quat(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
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
  View view;
  view.camera_id = camera_id;
  view.track_body = trunk_body_;
  view.azimuth_deg = azimuth;
  view.elevation_deg = elevation;
  view.distance_m = distance;
  return renderer_->render(d_, view, width, height);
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
