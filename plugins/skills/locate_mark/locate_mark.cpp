// SPDX-License-Identifier: Apache-2.0
// locate_mark: holds the head still, averages the mapped floor target (the scheduler maps the
// best detection with the configured mapping plugin) over `frames` frames, and decides the paw:
// the nearest front paw that can be lifted with a balance shift of `margin_m` and reaches the
// target after it (exact IK, confirmed by the configured reach instance). Outcomes: succeeded,
// unreachable (with the reason), lost (the mark is not mapped for `max_missed_frames` frames).
#include <cstdio>

#include "locate_core.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint {
namespace {

class LocateMark final : public Skill {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.integer("frames", 5, "mapped frames averaged into the target").range(1, 100);
    s.integer("max_missed_frames", 30, "frames without a mapped mark before outcome lost")
        .range(1, 10000);
    s.number("margin_m", 0.015, "centre-of-mass margin the balance shift must give")
        .range(0.0, 0.1);
    return s;
  }
  static const char* description() {
    return "map the mark to the floor (averaged), choose the nearest front paw that reaches it "
           "and can be lifted stably; outcomes: succeeded, unreachable, lost. Blackboard: writes "
           "mark.target_m, mark.feet_m, mark.pixel, reach.leg, reach.solver, reach.reason";
  }

  SkillResult tick(SkillTick& t) override {
    const RobotModel& model = skills::robot_of(*this);
    const JointVector hold = skills::commanded_joints(t);
    skills::send_joints(t, model, hold, head_joints(), 0.0, context().instance);
    if (t.tick.perception.frame == nullptr) return SkillResult::running();
    if (t.tick.perception.target && t.tick.perception.target->ok()) {
      sum_ += t.tick.perception.target->point_m;
      ++count_;
      missed_ = 0;
      if (!t.tick.perception.detections.empty())
        t.blackboard.set(skills::key::kPixel, t.tick.perception.detections.front().centre_px);
    } else if (++missed_ >= max_missed_) {
      return SkillResult::failed("lost", "the mark was not mapped in " + std::to_string(missed_) +
                                             " frames");
    }
    if (count_ < frames_) return SkillResult::running();

    const Eigen::Vector3d target = sum_ / count_;
    const JointVector& measured = t.tick.sensors.joint_rad;
    t.blackboard.set(skills::key::kTarget, target);
    t.blackboard.set(skills::key::kFeetAtLocate, skills::paw_contacts(model, measured));
    const skills::PawDecision d =
        skills::decide_paw(model, t.tick.stages, measured, target, margin_m_);
    t.blackboard.set(skills::key::kChoiceReason, d.reason);
    char where[96];
    std::snprintf(where, sizeof where, "mark at (%.3f, %.3f) m: ", target.x(), target.y());
    if (!d.leg) return SkillResult::failed("unreachable", where + d.reason);
    t.blackboard.set(skills::key::kLeg, *d.leg);
    t.blackboard.set(skills::key::kSolver, d.solver);
    return SkillResult::succeeded(where + d.reason);
  }

 protected:
  void on_configure(const ParamSet& p) override {
    (void)skills::robot_of(*this);
    frames_ = static_cast<int>(p.get_int("frames"));
    max_missed_ = static_cast<int>(p.get_int("max_missed_frames"));
    margin_m_ = p.get_number("margin_m");
  }
  void on_activate() override {
    sum_.setZero();
    count_ = 0;
    missed_ = 0;
  }

 private:
  int frames_ = 5;
  int max_missed_ = 30;
  double margin_m_ = 0.015;
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  int count_ = 0;
  int missed_ = 0;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::LocateMark, "locate_mark");
