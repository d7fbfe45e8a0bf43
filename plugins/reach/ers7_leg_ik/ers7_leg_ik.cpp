// SPDX-License-Identifier: Apache-2.0
// ers7_leg_ik: the exact closed-form leg IK of pawprint/kinematics/leg_ik.hpp as a reach-stage
// plugin, one instance per leg. The geometry comes from the config's robot description
// (robot.description), never from numbers here.
#include <string>

#include "pawprint/core/errors.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/kinematics/leg_ik.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::ers7_leg_ik {
namespace {

struct Ers7LegIkSettings {
  Leg leg = Leg::LF;  ///< required (no default)
};

class Ers7LegIk final : public LegSolver {
 public:
  static SettingsSchema<Ers7LegIkSettings> settings_schema() {
    SettingsSchema<Ers7LegIkSettings> s;
    // Required: with one instance per leg, a default would silently give four left fronts.
    s.choice("leg", &Ers7LegIkSettings::leg,
             {{"LF", Leg::LF}, {"RF", Leg::RF}, {"LH", Leg::LH}, {"RH", Leg::RH}},
             "the leg this instance solves for")
        .require();
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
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
    leg_ = settings_schema().fill(params).leg;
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
}  // namespace pawprint::ers7_leg_ik

PAWPRINT_REGISTER_PLUGIN(pawprint::LegSolver, pawprint::ers7_leg_ik::Ers7LegIk, "ers7_leg_ik");
