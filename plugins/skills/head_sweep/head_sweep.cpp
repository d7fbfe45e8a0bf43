// SPDX-License-Identifier: Apache-2.0
// head_sweep: the search. The head pans to one side and the other at the first tilt, then lowers
// to the next tilt and pans back, and so on (a boustrophedon over pan × tilt), on smooth
// speed-limited trajectories. Succeeds as soon as the detector has reported a mark in
// `confirm_frames` consecutive camera frames (the head then stops where it is, so the mark stays
// in view); outcome `not_found` after the whole sweep without that.
#include <vector>

#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint {
namespace {

class HeadSweep final : public Skill {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    s.numbers("tilt_levels_rad", {-0.35, -0.75, -1.3}, "head tilts to sweep at, in order")
        .range(-1.6, 1.6);
    s.number("pan_max_rad", 0.9, "the sweep pans between -pan_max_rad and +pan_max_rad")
        .range(0.0, 1.6);
    s.number("nod_rad", -0.2, "head nod during the sweep").range(-1.6, 1.6);
    s.number("max_speed_rad_s", 0.8, "fastest head joint speed while sweeping").range(0.01, 10.0);
    s.integer("confirm_frames", 3, "consecutive frames with a mark that end the search")
        .range(1, 100);
    return s;
  }
  static const char* description() {
    return "search: sweep the head left/right at decreasing tilts until the mark is detected in "
           "N consecutive frames; outcomes: succeeded, not_found";
  }
  static SkillPorts ports() {
    return SkillPorts()
        .writes(skills::key::kPixel, "the mark's pixel in the last frame with a detection")
        .may_read(skills::key::kCommanded,
                  "starts from the joints last commanded (the measured ones if none was)")
        .writes(skills::key::kCommanded, "the joints it commands, every tick");
  }

  SkillResult tick(SkillTick& t) override {
    const RobotModel& model = skills::robot_of(*this);
    if (const CameraFrame* frame = t.tick.perception.frame) {
      (void)frame;
      if (t.tick.perception.detections.empty()) {
        consecutive_ = 0;
      } else {
        ++consecutive_;
        t.blackboard.set(skills::key::kPixel, t.tick.perception.detections.front().centre_px);
      }
    }
    const JointVector now = skills::commanded_joints(t);
    if (consecutive_ >= confirm_frames_) {
      skills::send_joints(t, model, now, head_joints(), max_speed_, context().instance);
      return SkillResult::succeeded("mark seen in " + std::to_string(consecutive_) +
                                    " consecutive frames");
    }
    if (!segment_ || segment_->done(t.time_in_state_s - segment_start_s_)) {
      if (next_ >= waypoints_.size()) {
        return SkillResult::failed("not_found", "no mark in a full head sweep (" +
                                                    std::to_string(tilts_.size()) + " tilts, ±" +
                                                    std::to_string(pan_max_) + " rad pan)");
      }
      JointVector goal = now;
      set_head_angles(goal, waypoints_[next_++]);
      segment_ = JointTrajectory(model, now, goal, head_joints(), max_speed_);
      segment_start_s_ = t.time_in_state_s;
    }
    skills::send_joints(t, model, segment_->at(t.time_in_state_s - segment_start_s_), head_joints(),
                        max_speed_, context().instance);
    return SkillResult::running();
  }

 protected:
  void on_configure(const ParamSet& p) override {
    tilts_ = p.get_numbers("tilt_levels_rad");
    if (tilts_.empty()) throw PluginError("head_sweep: tilt_levels_rad needs at least one tilt");
    pan_max_ = p.get_number("pan_max_rad");
    const double nod = p.get_number("nod_rad");
    max_speed_ = p.get_number("max_speed_rad_s");
    confirm_frames_ = static_cast<int>(p.get_int("confirm_frames"));
    // Centre of the first tilt, then alternate sides: each tilt is swept edge to edge.
    double side = 1.0;  // +pan looks left: left first
    waypoints_.push_back({tilts_[0], 0.0, nod});
    for (double tilt : tilts_) {
      waypoints_.push_back({tilt, side * pan_max_, nod});
      waypoints_.push_back({tilt, -side * pan_max_, nod});
      side = -side;
    }
  }
  void on_activate() override {
    consecutive_ = 0;
    next_ = 0;
    segment_.reset();
  }

 private:
  std::vector<double> tilts_;
  double pan_max_ = 0.9;
  double max_speed_ = 0.8;
  int confirm_frames_ = 3;
  std::vector<HeadAngles> waypoints_;
  std::size_t next_ = 0;
  std::optional<JointTrajectory> segment_;
  double segment_start_s_ = 0.0;
  int consecutive_ = 0;
};

}  // namespace
}  // namespace pawprint

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::HeadSweep, "head_sweep");
