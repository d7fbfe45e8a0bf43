// SPDX-License-Identifier: Apache-2.0
// `pawprint camera-pose TILT PAN NOD [--robot FILE] [--json]`: head-chain forward kinematics.
// Prints the camera position (m) and its image-right, image-down and optical-axis directions in
// the body frame, plus the pinhole intrinsics the description selects.
#include <iostream>

#include "command.hpp"
#include "pawprint/kinematics/robot_model.hpp"

namespace {

using namespace pawprint;

struct Options {
  std::string robot;
  std::vector<double> head;
  bool json = false;
};

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void run(const Options& o) {
  const auto model = load_robot_model_or_throw(o.robot);
  const HeadAngles h{o.head[0], o.head[1], o.head[2]};
  const CameraPose c = model->camera_pose(h);
  const PinholeIntrinsics& k = model->camera().intrinsics();
  bool inside = true;
  for (int j = 0; j < 3; ++j) inside = inside && model->head().joints[j].limits.contains(o.head[j]);
  if (o.json) {
    cli::print_json({{"head_rad", {h.tilt_rad, h.pan_rad, h.nod_rad}},
                     {"within_limits", inside},
                     {"position_m", vec(c.position_m)},
                     {"image_right", vec(c.axes.col(0))},
                     {"image_down", vec(c.axes.col(1))},
                     {"optical_axis", vec(c.axes.col(2))},
                     {"intrinsics",
                      {{"source", model->camera().use_calibrated ? "calibrated" : "fov"},
                       {"width_px", k.width_px},
                       {"height_px", k.height_px},
                       {"fx_px", k.fx_px},
                       {"fy_px", k.fy_px},
                       {"cx_px", k.cx_px},
                       {"cy_px", k.cy_px}}},
                     {"robot", o.robot}});
    return;
  }
  if (!inside) std::cerr << "warning: the head angles are outside the joint limits\n";
  auto line = [](const char* name, const Eigen::Vector3d& v, const char* unit) {
    std::printf("%-13s %10.6f %10.6f %10.6f%s\n", name, v.x(), v.y(), v.z(), unit);
  };
  std::printf("camera at tilt %.6f pan %.6f nod %.6f rad, body frame\n", h.tilt_rad, h.pan_rad,
              h.nod_rad);
  line("position", c.position_m, "  m");
  line("image right", c.axes.col(0), "");
  line("image down", c.axes.col(1), "");
  line("optical axis", c.axes.col(2), "");
  std::printf("intrinsics    %dx%d px, fx %.3f fy %.3f cx %.3f cy %.3f px (%s)\n", k.width_px,
              k.height_px, k.fx_px, k.fy_px, k.cx_px, k.cy_px,
              model->camera().use_calibrated ? "calibrated" : "from the fields of view");
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->robot = default_robot_description_path(PAWPRINT_SOURCE_DIR).string();
  CLI::App* cmd = app.add_subcommand("camera-pose",
                                     "Head-chain FK: TILT PAN NOD (rad) → camera position and "
                                     "axes in the body frame");
  cmd->add_option("head", o->head, "TILT PAN NOD in radians")->required()->expected(3);
  cmd->add_option("--robot", o->robot, "robot description")->capture_default_str();
  cmd->add_flag("--json", o->json, "machine-readable output");
  cmd->callback([o] { run(*o); });
}

}  // namespace

PAWPRINT_CLI_COMMAND(camera_pose, setup);
