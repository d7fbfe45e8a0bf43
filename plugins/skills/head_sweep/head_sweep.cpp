// SPDX-License-Identifier: Apache-2.0
// head_sweep: the search. The head pans to one side and the other at the first tilt, then lowers
// to the next tilt and pans back, and so on (a boustrophedon over pan × tilt), on smooth
// speed-limited trajectories. Succeeds as soon as the detector has reported a mark in
// `confirm_frames` consecutive camera frames (the head then stops where it is, so the mark stays
// in view); outcome `not_found` after the whole sweep without that.
#include <vector>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint::head_sweep {
namespace {

struct HeadSweepSettings {
  std::vector<double> tilt_levels_rad{-0.35, -0.75, -1.3};
  double pan_max_rad = 0.9;
  double nod_rad = -0.2;
  double max_speed_rad_s = 0.8;
  int confirm_frames = 3;
};

class HeadSweep final : public Skill {
 public:
  static SettingsSchema<HeadSweepSettings> settings_schema() {
    using S = HeadSweepSettings;
    SettingsSchema<S> s;
    s.numbers("tilt_levels_rad", &S::tilt_levels_rad, "head tilts to sweep at, in order")
        .range(-1.6, 1.6);
    s.number("pan_max_rad", &S::pan_max_rad, "the sweep pans between -pan_max_rad and +pan_max_rad")
        .range(0.0, 1.6);
    s.number("nod_rad", &S::nod_rad, "head nod during the sweep").range(-1.6, 1.6);
    s.number("max_speed_rad_s", &S::max_speed_rad_s, "fastest head joint speed while sweeping")
        .range(0.01, 10.0);
    s.integer("confirm_frames", &S::confirm_frames,
              "consecutive frames with a mark that end the search")
        .range(1, 100);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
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
    if (consecutive_ >= settings_.confirm_frames) {
      skills::send_joints(t, model, now, head_joints(), settings_.max_speed_rad_s,
                          context().instance);
      return SkillResult::succeeded("mark seen in " + std::to_string(consecutive_) +
                                    " consecutive frames");
    }
    if (!segment_ || segment_->done(t.time_in_state_s - segment_start_s_)) {
      if (next_ >= waypoints_.size()) {
        return SkillResult::failed(
            "not_found", "no mark in a full head sweep (" +
                             std::to_string(settings_.tilt_levels_rad.size()) + " tilts, ±" +
                             std::to_string(settings_.pan_max_rad) + " rad pan)");
      }
      JointVector goal = now;
      set_head_angles(goal, waypoints_[next_++]);
      segment_ = JointTrajectory(model, now, goal, head_joints(), settings_.max_speed_rad_s);
      segment_start_s_ = t.time_in_state_s;
    }
    skills::send_joints(t, model, segment_->at(t.time_in_state_s - segment_start_s_), head_joints(),
                        settings_.max_speed_rad_s, context().instance);
    return SkillResult::running();
  }

 protected:
  void on_configure(const ParamSet& p) override {
    settings_ = settings_schema().fill(p);
    const std::vector<double>& tilts = settings_.tilt_levels_rad;
    if (tilts.empty()) throw PluginError("head_sweep: tilt_levels_rad needs at least one tilt");
    const double pan_max = settings_.pan_max_rad;
    const double nod = settings_.nod_rad;
    // Centre of the first tilt, then alternate sides: each tilt is swept edge to edge.
    double side = 1.0;  // +pan looks left: left first
    waypoints_.push_back({tilts[0], 0.0, nod});
    for (double tilt : tilts) {
      waypoints_.push_back({tilt, side * pan_max, nod});
      waypoints_.push_back({tilt, -side * pan_max, nod});
      side = -side;
    }
  }
  void on_activate() override {
    consecutive_ = 0;
    next_ = 0;
    segment_.reset();
  }

 private:
  HeadSweepSettings settings_;
  std::vector<HeadAngles> waypoints_;
  std::size_t next_ = 0;
  std::optional<JointTrajectory> segment_;
  double segment_start_s_ = 0.0;
  int consecutive_ = 0;
};

}  // namespace
}  // namespace pawprint::head_sweep

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::head_sweep::HeadSweep, "head_sweep");
