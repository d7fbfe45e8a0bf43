// SPDX-License-Identifier: Apache-2.0
// head_sweep: the search. The head pans to one side and the other at the first tilt, then lowers
// to the next tilt and pans back, and so on (a boustrophedon over pan × tilt), on smooth
// speed-limited trajectories. Every plausible detection (the scheduler's floor check has set
// aside what cannot be the mark) is a candidate at its floor point; detections of one thing in
// several frames are merged into one candidate. A candidate seen in `confirm_frames` consecutive
// frames is confirmed. The sweep stops as soon as a confirmed candidate is reachable by a front
// paw (skills::decide_paw, the paw decision locate_mark makes; the head then stops where it is, so
// the mark stays in view); otherwise it sweeps to the end and chooses the reachable candidate
// nearest a front paw, else the nearest confirmed one (locate_mark then says why it is out of
// reach). The choice goes on the blackboard (search.aim_m); outcome `not_found` if nothing was
// confirmed.
#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "pawprint/core/settings_schema.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/reach_zone.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint::head_sweep {
namespace {

struct HeadSweepSettings {
  std::vector<double> tilt_levels_rad{-0.35, -0.75, -1.3};
  double pan_max_rad = 0.9;
  double nod_rad = -0.2;
  double max_speed_rad_s = 0.8;
  int confirm_frames = 3;
  double merge_radius_m = 0.03;
  double ruled_out_radius_m = 0.06;
  double margin_m = 0.015;
  double lift_m = 0.03;
  double press_m = 0.002;
};

/// One thing seen on the floor during the sweep.
struct Candidate {
  Eigen::Vector3d point_m;  ///< body frame: the mean floor point of its whole (else all) frames
  int frames = 0;           ///< frames it was seen in
  int streak = 0;           ///< consecutive frames up to the last one
  int whole_frames = 0;     ///< frames in which the floor check judged it the whole mark
  bool confirmed = false;   ///< seen in confirm_frames consecutive frames
  bool ruled_out = false;   ///< near a candidate locate_mark lost before (search.ruled_out_m)
  /// Head angles of the frame it was last seen whole in (else last seen in): where the head
  /// returns when the sweep chooses it at its end, so locate_mark starts from a view of it.
  HeadAngles view;
  std::optional<skills::PawDecision> decision;  ///< once confirmed: can a front paw reach it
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
              "consecutive frames a candidate must be seen in to be confirmed")
        .range(1, 100);
    s.number("merge_radius_m", &S::merge_radius_m,
             "detections whose floor points lie within this of a candidate's are that candidate")
        .range(0.001, 0.5);
    s.number("ruled_out_radius_m", &S::ruled_out_radius_m,
             "a candidate within this of one locate_mark lost before (search.ruled_out_m) is "
             "passed over (locate_mark's aim_radius_m)")
        .range(0.001, 0.5);
    s.number("margin_m", &S::margin_m,
             "the reach check that ends the sweep early (locate_mark's paw decision): the "
             "centre-of-mass margin of the balance shift")
        .range(0.0, 0.1);
    s.number("lift_m", &S::lift_m, "the reach check's hover height (as locate_mark's)")
        .range(0.005, 0.1);
    s.number("press_m", &S::press_m, "the reach check's press depth (as locate_mark's)")
        .range(0.0, 0.02);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "search: sweep the head left/right at decreasing tilts; every plausible detection is a "
           "candidate; stop at the first confirmed one a front paw can reach, else choose at the "
           "end of the sweep (the reachable one nearest a paw, else the nearest); outcomes: "
           "succeeded, not_found";
  }
  static SkillPorts ports() {
    return SkillPorts()
        .writes(skills::key::kPixel, "the mark's pixel in the last frame with a detection")
        .writes(skills::key::kSearchAim, "the chosen candidate's floor point (body frame)")
        .writes(skills::key::kSearchAimReachable, "whether a front paw reaches that candidate")
        .may_read(skills::key::kRuledOut, "candidates locate_mark lost before: passed over")
        .may_read(skills::key::kCommanded,
                  "starts from the joints last commanded (the measured ones if none was)")
        .writes(skills::key::kCommanded, "the joints it commands, every tick");
  }

  SkillResult tick(SkillTick& t) override {
    const RobotModel& model = skills::robot_of(*this);
    if (const CameraFrame* frame = t.tick.perception.frame) see(t, model, *frame);
    const JointVector now = skills::commanded_joints(t);
    if (returning_) {
      // Chosen at the end of the sweep: back to the view of it first.
      skills::send_joints(t, model, segment_->at(t.time_in_state_s - segment_start_s_),
                          head_joints(), settings_.max_speed_rad_s, context().instance);
      if (segment_->done(t.time_in_state_s - segment_start_s_))
        return choose(t, candidates_[returning_->first], returning_->second);
      return SkillResult::running();
    }
    for (Candidate& c : candidates_) {
      if (c.ruled_out) continue;
      if (!c.confirmed && c.streak >= settings_.confirm_frames) {
        c.confirmed = true;
        c.decision = skills::decide_paw(model, t.tick.stages, t.tick.sensors.joint_rad, c.point_m,
                                        settings_.margin_m, path_);
      }
      if (c.confirmed && c.decision->leg && c.streak > 0) {
        skills::send_joints(t, model, now, head_joints(), settings_.max_speed_rad_s,
                            context().instance);
        return choose(t, c,
                      fmt::format("seen in {} consecutive frames and reachable by {}", c.streak,
                                  leg_name(*c.decision->leg)));
      }
    }
    if (!segment_ || segment_->done(t.time_in_state_s - segment_start_s_)) {
      if (next_ >= waypoints_.size()) return end_of_sweep(t, model, now);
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
    path_.lift_m = settings_.lift_m;
    path_.press_m = settings_.press_m;
  }
  void on_activate() override {
    candidates_.clear();
    returning_.reset();
    next_ = 0;
    segment_.reset();
  }

 private:
  /// The frame's plausible detections into candidates: each at its floor point (the floor
  /// check's outline centroid, else the ray through its centre onto the floor of the measured
  /// stance: skills::detection_floor_point), merged with the nearest candidate within
  /// merge_radius_m.
  void see(SkillTick& t, const RobotModel& model, const CameraFrame& frame) {
    std::vector<bool> seen(candidates_.size(), false);
    const ViewGeometry view = view_geometry(model, t.tick.sensors.joint_rad, frame.head);
    for (const Detection& d : t.tick.perception.detections) {
      const std::optional<Eigen::Vector3d> p = skills::detection_floor_point(model, view, d);
      if (!p) continue;
      std::size_t best = candidates_.size();
      double best_m = settings_.merge_radius_m;
      for (std::size_t i = 0; i < candidates_.size(); ++i) {
        const double dist = (candidates_[i].point_m - *p).head<2>().norm();
        if (dist <= best_m) {
          best = i;
          best_m = dist;
        }
      }
      if (best == candidates_.size()) {
        Candidate fresh;
        fresh.point_m = *p;
        fresh.view = frame.head;
        candidates_.push_back(fresh);
        seen.push_back(false);
      }
      Candidate& c = candidates_[best];
      if (seen[best]) continue;  // one frame counts once
      seen[best] = true;
      // Without a floor check (no mark model) a detection not partly hidden counts as whole.
      const bool whole = d.floor.checked ? d.floor.whole : !d.partly_hidden;
      // Its point and view: from the frames that saw it whole once there is one (a partial
      // view's centroid lies off the mark's centre), else from every frame. The first whole
      // frame (n = 0) replaces what the partial ones gave.
      if (whole || c.whole_frames == 0) {
        const int n = whole ? c.whole_frames : c.frames;
        c.point_m = (c.point_m * n + *p) / (n + 1);
        c.view = frame.head;
      }
      ++c.frames;
      ++c.streak;
      if (whole) ++c.whole_frames;
    }
    if (const auto* lost = t.blackboard.find(skills::key::kRuledOut)) {
      for (Candidate& c : candidates_)
        for (const Eigen::Vector3d& q : *lost)
          if ((c.point_m - q).head<2>().norm() <= settings_.ruled_out_radius_m) c.ruled_out = true;
    }
    for (std::size_t i = 0; i < candidates_.size(); ++i)
      if (!seen[i]) candidates_[i].streak = 0;
    if (!t.tick.perception.detections.empty())
      t.blackboard.set(skills::key::kPixel, t.tick.perception.detections.front().centre_px);
  }

  SkillResult choose(SkillTick& t, const Candidate& c, const std::string& why) {
    t.blackboard.set(skills::key::kSearchAim, c.point_m);
    t.blackboard.set(skills::key::kSearchAimReachable, c.decision && c.decision->leg.has_value());
    return SkillResult::succeeded(fmt::format("candidate at ({:.3f}, {:.3f}) m {} ({})",
                                              c.point_m.x(), c.point_m.y(), why, tally()));
  }

  /// "3 candidate(s), 2 confirmed, 1 passed over (lost before)".
  std::string tally() const {
    int confirmed = 0;
    for (const Candidate& k : candidates_) confirmed += k.confirmed && !k.ruled_out;
    return fmt::format("{} candidate(s), {} confirmed{}", candidates_.size(), confirmed,
                       passed_over());
  }
  std::string passed_over() const {
    int ruled_out = 0;
    for (const Candidate& k : candidates_) ruled_out += k.ruled_out;
    return ruled_out > 0 ? fmt::format(", {} passed over (lost before)", ruled_out) : std::string();
  }

  /// The sweep is over: the confirmed candidate a front paw reaches nearest to it, else the
  /// confirmed one nearest a front paw (whole or not: a mark by the paw is often seen only partly
  /// hidden by it). One that is not the mark (a larger red patch glimpsed in part) is lost by
  /// locate_mark and passed over next time.
  SkillResult end_of_sweep(SkillTick& t, const RobotModel& model, const JointVector& now) {
    const std::array<Eigen::Vector3d, 4> paws =
        skills::paw_contacts(model, t.tick.sensors.joint_rad);
    const auto to_paw = [&](const Candidate& c) {
      return std::min((c.point_m - paws[static_cast<std::size_t>(Leg::LF)]).head<2>().norm(),
                      (c.point_m - paws[static_cast<std::size_t>(Leg::RF)]).head<2>().norm());
    };
    const Candidate* reachable = nullptr;
    const Candidate* nearest = nullptr;
    for (const Candidate& c : candidates_) {
      if (!c.confirmed || c.ruled_out) continue;
      if (nearest == nullptr || to_paw(c) < to_paw(*nearest)) nearest = &c;
      if (c.decision->leg && (reachable == nullptr || to_paw(c) < to_paw(*reachable)))
        reachable = &c;
    }
    if (reachable != nullptr) {
      return_to(t, model, now, *reachable,
                "reachable by " + std::string(leg_name(*reachable->decision->leg)) +
                    ", the nearest such at the end of the sweep");
      return SkillResult::running();
    }
    if (nearest != nullptr) {
      return_to(t, model, now, *nearest,
                "the nearest confirmed at the end of the sweep, none reachable (" +
                    nearest->decision->reason + ")");
      return SkillResult::running();
    }
    return SkillResult::failed(
        "not_found", fmt::format("no mark in a full head sweep ({} tilts, ±{:.2f} rad pan; {} "
                                 "candidate(s) seen, none in {} consecutive frames{})",
                                 settings_.tilt_levels_rad.size(), settings_.pan_max_rad,
                                 candidates_.size(), settings_.confirm_frames, passed_over()));
  }

  /// Chosen at the end of the sweep: turn the head back to where it saw the candidate.
  void return_to(SkillTick& t, const RobotModel& model, const JointVector& now,
                 const Candidate& chosen, std::string why) {
    JointVector goal = now;
    set_head_angles(goal, chosen.view);
    segment_ = JointTrajectory(model, now, goal, head_joints(), settings_.max_speed_rad_s);
    segment_start_s_ = t.time_in_state_s;
    returning_.emplace(static_cast<std::size_t>(&chosen - candidates_.data()), std::move(why));
    skills::send_joints(t, model, now, head_joints(), settings_.max_speed_rad_s,
                        context().instance);
  }

  HeadSweepSettings settings_;
  skills::ReachPathRequest path_;
  std::vector<HeadAngles> waypoints_;
  std::size_t next_ = 0;
  std::optional<JointTrajectory> segment_;
  double segment_start_s_ = 0.0;
  std::vector<Candidate> candidates_;
  std::optional<std::pair<std::size_t, std::string>> returning_;  ///< chosen: index, why
};

}  // namespace
}  // namespace pawprint::head_sweep

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::head_sweep::HeadSweep, "head_sweep");
