// SPDX-License-Identifier: Apache-2.0
// ers7_leg_ik: the exact closed-form leg IK of pawprint/kinematics/leg_ik.hpp as a reach-stage
// plugin, one instance per leg. The geometry comes from the config's robot description
// (robot.description), never from numbers here.
#include <string>

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/leg_ik.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint {
namespace {

class Ers7LegIk final : public LegSolver {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    // Required: with one instance per leg, a default would silently give four left fronts.
    s.required("leg", ParamType::choice, "the leg this instance solves for").choices = {"LF", "RF",
                                                                                        "LH", "RH"};
    return s;
  }
  static const char* description() {
    return "exact closed-form IK of one ERS-7 leg (knee offsets, tilted shank) from the robot "
           "description";
  }

  Leg leg() const override { return leg_; }

  IkResult solve(const Eigen::Vector3d& target_m, FootPoint point,
                 const LegAngles& current_rad) const override {
    return robot_->solve_leg(leg_, target_m, point, current_rad);
  }

  Eigen::Vector3d forward(const LegAngles& angles_rad, FootPoint point) const override {
    return robot_->foot_point(leg_, angles_rad, point);
  }

 protected:
  void on_configure(const ParamSet& params) override {
    leg_ = *leg_from_name(params.get_string("leg"));  // the schema allows only leg names
    robot_ = context().robot;
    if (!robot_) {
      throw PluginError("ers7_leg_ik (" + context().instance +
                        "): the config has no robot description; add\n  robot:\n    description: "
                        "<path to configs/robots/ers7.yaml>");
    }
  }

 private:
  Leg leg_ = Leg::LF;
  std::shared_ptr<const RobotModel> robot_;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::LegSolver, pawprint::Ers7LegIk, "ers7_leg_ik");
