// SPDX-License-Identifier: Apache-2.0
// locate_mark: turns the head until the mark is near the image centre (look_at on the mapped
// target), then holds the head still, averages the mapped floor target (the scheduler maps the
// best detection with the configured mapping plugin) over `frames` frames, and decides the paw:
// the nearest front paw that can be lifted with a balance shift of `margin_m` and reaches the
// target after it (exact IK, confirmed by the configured reach instance). Outcomes: succeeded,
// unreachable (with the reason), lost (the mark is not mapped for `max_missed_frames` frames).
// With locate_poses_rad, a mark still not mapped from the fixed pose is `unreachable`: the poses
// cover the region the paws reach, so a mark they cannot map lies outside it (without this a
// lookup-table config would go back to searching, find the same mark, and loop). The search's
// choice is first looked for from the next locate poses nearest it (its point is off the mark's
// centre when the sweep saw only part of the mark), at most max_view_changes of them.
// A mark seen partly hidden (Detection::partly_hidden: by the robot's own body or the image
// edge) is never averaged: its centroid is not its centre. After `frames` such frames at one head
// pose, locate_mark looks from another one: a re-aim at the mark (look_at) with another nod angle,
// which moves the camera, that the link shapes predict to see the mark whole; then its other
// locate_poses_rad. A mark seen only partly hidden from every pose it may use, or from
// max_view_changes + 1 poses, ends `unreachable` with the reason; but the search's candidate that
// was never seen whole and never hidden by the robot ends `lost` and is ruled out (give_up).
// The same split when the search's choice is not mapped here at all: a choice judged reachable is
// ruled out and `lost` (the next search passes over it), one judged out of reach `unreachable`.
// The frames averaged must also hold still (steady_count_ratio, steady_centre_px): with the head
// still, a detection that grows, shrinks or moves means something moves over or near the mark (in
// the eval: a ball the robot had pushed, rolling across it) or the mark moves; the oldest frame is
// dropped and the look goes on until `frames` frames agree, for at most max_unsteady_s (then
// outcome `unsteady`).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "pawprint/core/errors.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/kinematics/body_shapes.hpp"
#include "pawprint/kinematics/camera_geometry.hpp"
#include "pawprint/locate_mark/locate_core.hpp"
#include "pawprint/runtime/registry.hpp"
#include "pawprint/skills/reach_zone.hpp"
#include "pawprint/skills/skill_support.hpp"

namespace pawprint::locate_mark {
namespace {

struct LocateMarkSettings {
  int frames = 5;
  int max_missed_frames = 30;
  double centre_tolerance_px = 20.0;
  std::vector<double> locate_poses_rad;  ///< tilt, pan, nod triples
  int max_centring_moves = 4;
  double settle_s = 0.3;
  double margin_m = 0.015;
  bool keep_paw = false;
  double lift_m = 0.03;
  double press_m = 0.002;
  int max_view_changes = 4;
  double steady_count_ratio = 0.02;
  double steady_centre_px = 0.3;
  double max_unsteady_s = 5.0;
  double aim_radius_m = 0.06;
};

class LocateMark final : public Skill {
 public:
  static SettingsSchema<LocateMarkSettings> settings_schema() {
    using S = LocateMarkSettings;
    SettingsSchema<S> s;
    s.integer("frames", &S::frames, "mapped frames averaged into the target").range(1, 100);
    s.integer("max_missed_frames", &S::max_missed_frames,
              "frames without a mapped mark before outcome lost")
        .range(1, 10000);
    s.number("centre_tolerance_px", &S::centre_tolerance_px,
             "first turn the head until the mark is this close to the image centre (a mark at the "
             "edge is partly cut off, which biases its centre); 0: no centring")
        .range(0.0, 1000.0);
    s.numbers("locate_poses_rad", &S::locate_poses_rad,
              "fixed head poses (tilt, pan, nod triples) to locate from when the mapper cannot map "
              "the mark at the current pose (e.g. lookup tables built for these poses only): the "
              "head goes to the nearest one and stays (no centring; none either when the head "
              "already is at one). Empty: the mapper's own poses (FloorMapper::fixed_head_poses: "
              "a lookup table's), none if it maps from any pose");
    s.integer("max_centring_moves", &S::max_centring_moves, "head moves tried to centre the mark")
        .range(0, 100);
    s.number("settle_s", &S::settle_s, "wait after a head move before using frames")
        .range(0.0, 10.0);
    s.number("margin_m", &S::margin_m, "centre-of-mass margin the balance shift must give")
        .range(0.0, 0.1);
    s.boolean("keep_paw", &S::keep_paw,
              "re-locate after the weight shift for the paw already chosen (blackboard "
              "reach.leg): only it is considered, with no further shift; if it cannot reach "
              "the new location the blackboard keeps the first one");
    s.number("lift_m", &S::lift_m,
             "hover height of the reach path that is checked (and executed by reach_paw: "
             "blackboard reach.path)")
        .range(0.005, 0.1);
    s.number("press_m", &S::press_m,
             "press depth of the checked reach path (blackboard reach.path)")
        .range(0.0, 0.02);
    s.integer("max_view_changes", &S::max_view_changes,
              "head poses tried after the mark was seen partly hidden, before outcome "
              "unreachable (bounds the time locate takes: each costs a head move and frames)")
        .range(0, 50);
    s.number("steady_count_ratio", &S::steady_count_ratio,
             "the frames averaged must hold still: each detection's pixel count within this share "
             "of their mean (with the head still, a detection that grows or shrinks means "
             "something moves over the mark); 0: no check")
        .range(0.0, 1.0);
    s.number("steady_centre_px", &S::steady_centre_px,
             "likewise each detection's centre within this many pixels of their mean; 0: no check")
        .range(0.0, 100.0);
    s.number("max_unsteady_s", &S::max_unsteady_s,
             "how long to wait for `frames` frames that hold still before outcome unsteady")
        .range(0.0, 60.0);
    s.number("aim_radius_m", &S::aim_radius_m,
             "with a candidate chosen by the search (blackboard search.aim_m; with keep_paw the "
             "located mark), only detections whose floor point lies within this of it are "
             "located: another mark or red thing in view is not this one")
        .range(0.005, 1.0);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() {
    return "map the mark to the floor (averaged over frames that hold still), choose the nearest "
           "front paw that reaches it and can be lifted stably; outcomes: succeeded, unreachable, "
           "lost, unsteady";
  }
  static SkillPorts ports() {
    return SkillPorts()
        .may_read(skills::key::kLeg, "with keep_paw: the paw already chosen (none: choose again)")
        .may_read(skills::key::kSearchAim,
                  "the candidate the search chose: locate it and no other (none: the best "
                  "detection)")
        .may_read(skills::key::kRuledOut, "the candidates lost before (added to)")
        .may_read(skills::key::kSearchAimReachable,
                  "whether the search judged its choice reachable (a reachable one never judged "
                  "whole is handed back to the search)")
        .may_write(skills::key::kRuledOut,
                   "adds the search's candidate when it is lost here (not the mark seen from "
                   "here), so the next search passes over it")
        .writes(skills::key::kTarget, "the averaged floor target (body frame)")
        .writes(skills::key::kTargetSpread,
                "the spread of the averaged frames (RMS distance from their mean along the floor)")
        .writes(skills::key::kFeetAtLocate, "the four paw contact points when it was located")
        .writes(skills::key::kRelocateChange,
                "with keep_paw: how far this location moves the mark from the previous one "
                "carried along with the standing feet (0 on a first location)")
        .writes(skills::key::kLeg, "the paw that reaches it")
        .writes(skills::key::kSolver, "the reach instance of that paw")
        .writes(skills::key::kChoiceReason, "why this paw")
        .writes(skills::key::kPath, "the reach path it checked (lift_m, press_m), for reach_paw")
        .may_write(skills::key::kPixel, "the mark's pixel in the last mapped frame")
        .may_read(skills::key::kCommanded,
                  "starts from the joints last commanded (the measured ones if none was)")
        .writes(skills::key::kCommanded, "the joints it commands, every tick");
  }

  SkillResult tick(SkillTick& t) override {
    const RobotModel& model = skills::robot_of(*this);
    if (!poses_resolved_) {
      // No locate_poses_rad: the mapper's own poses (a lookup table's; none for calibration),
      // the same the reach zone is computed from.
      if (settings_.locate_poses_rad.empty()) poses_ = skills::mapper_head_poses(t.tick.stages);
      poses_resolved_ = true;
    }
    if (!aim_read_) {
      // The one to locate: with keep_paw the mark located before, else the search's choice.
      const Eigen::Vector3d* located = t.blackboard.find(skills::key::kTarget);
      const Eigen::Vector3d* chosen = t.blackboard.find(skills::key::kSearchAim);
      from_located_ = settings_.keep_paw && located != nullptr;
      if (from_located_)
        aim_ = *located;
      else if (chosen != nullptr)
        aim_ = *chosen;
      const bool* reachable = t.blackboard.find(skills::key::kSearchAimReachable);
      aim_reachable_ = !from_located_ && chosen != nullptr && reachable != nullptr && *reachable;
      aim_read_ = true;
    }
    const double head_age = t.time_in_state_s - head_move_s_;
    const JointVector q = head_move_ ? head_move_->at(head_age) : skills::commanded_joints(t);
    skills::send_joints(t, model, q, head_joints(), 0.0, context().instance);
    if (t.tick.perception.frame == nullptr) return SkillResult::running();
    const bool settled = !head_move_ || head_age >= head_move_->duration_s() + settings_.settle_s;
    if (!settled) return SkillResult::running();
    const Perception& seen = aim_ ? around_aim(t, model) : t.tick.perception;
    if (aim_ && !aimed_) {
      // The search may have ended looking elsewhere: turn to the chosen candidate first (to the
      // locate pose nearest it where the mapper maps only from fixed poses).
      aimed_ = true;
      if (seen.detections.empty()) {
        const JointVector now = skills::commanded_joints(t);
        JointVector goal = now;
        if (!poses_.empty()) {
          const HeadAngles chosen = skills::locate_head_pose(model, *aim_, poses_, head_angles(now),
                                                             head_angles(now).nod_rad);
          for (const HeadAngles& h : poses_)
            if (same_pose(h, chosen, 1e-9)) at_fixed_pose_ = &h;
          set_head_angles(goal, chosen);
          centring_ = false;
        } else {
          set_head_angles(goal, look_at(model, *aim_, head_angles(now), head_angles(now).nod_rad));
        }
        move_head(model, now, goal, t);
        return SkillResult::running();
      }
    }
    const bool mapped = seen.target && seen.target->ok();
    if (mapped) last_mapped_m_ = seen.target->point_m;
    if (!mapped && seen.target) not_mapped_why_ = seen.target->reason;
    if (!mapped && !seen.detections.empty()) ++missed_detected_;
    if (!poses_.empty() && !head_move_ && !seen.detections.empty()) {
      // At one of the fixed poses: locate from here, no centring (the mapper may work only
      // there). Seen but not mapped elsewhere: go to the fixed pose nearest the mark (its floor
      // point from the head-chain geometry, then the head angles aiming at it).
      const HeadAngles here = head_angles(skills::commanded_joints(t));
      for (const HeadAngles& h : poses_) {
        if (std::fabs(h.tilt_rad - here.tilt_rad) < 1e-3 &&
            std::fabs(h.pan_rad - here.pan_rad) < 1e-3 &&
            std::fabs(h.nod_rad - here.nod_rad) < 1e-3) {
          centring_ = false;
          at_fixed_pose_ = &h;
        }
      }
    }
    // After the check above: a re-location starts at the fixed pose the first location was made
    // from, and mapping there says nothing about mapping off the poses (in the other order a
    // lookup-table config was taken for one that maps anywhere, and its next views were re-aims
    // between the tables, which map only where a table's head tolerance happens to reach).
    if (mapped && at_fixed_pose_ == nullptr) maps_off_poses_ = true;
    if (!poses_.empty() && !head_move_ && centring_ && !mapped && !seen.detections.empty()) {
      const JointVector now = skills::commanded_joints(t);
      const auto at = kinematic_floor_point(model, now, seen.detections.front().centre_px);
      if (!at) return SkillResult::running();
      // The same choice as the reach zone's (reach_zone.hpp: locate_head_pose).
      const HeadAngles chosen =
          skills::locate_head_pose(model, *at, poses_, head_angles(now), head_angles(now).nod_rad);
      const HeadAngles* best = &poses_.front();
      for (const HeadAngles& h : poses_)
        if (same_pose(h, chosen, 1e-9)) best = &h;
      JointVector goal = now;
      set_head_angles(goal, *best);
      move_head(model, now, goal, t);
      centring_ = false;
      at_fixed_pose_ = best;
      return SkillResult::running();
    }
    if (centring_ && mapped && !seen.detections.empty()) {
      const Eigen::Vector2d px = seen.detections.front().centre_px;
      const PinholeIntrinsics& k = model.camera().intrinsics();
      const double off = (px - Eigen::Vector2d(k.cx_px, k.cy_px)).norm();
      if (off > settings_.centre_tolerance_px && moves_ < settings_.max_centring_moves) {
        const JointVector now = skills::commanded_joints(t);
        JointVector goal = now;
        set_head_angles(
            goal, look_at(model, seen.target->point_m, head_angles(now), head_angles(now).nod_rad));
        move_head(model, now, goal, t);
        ++moves_;
        return SkillResult::running();
      }
      centring_ = false;  // centred (or as centred as the head allows): average from here
      return SkillResult::running();
    }
    const Detection* best_seen = seen.detections.empty() ? nullptr : &seen.detections.front();
    // The floor check (the config's mark: model; the scheduler has already set aside what cannot
    // be the mark): a plausible region it could not judge whole may hold only part of the mark,
    // and the centre of a part is not the mark's.
    const bool not_judged_whole = best_seen != nullptr && best_seen->floor.checked &&
                                  !best_seen->floor.whole && !best_seen->partly_hidden;
    if (mapped && best_seen != nullptr && (best_seen->partly_hidden || not_judged_whole)) {
      // Not averaged; frames averaged here before are dropped too (only an unbroken run of
      // frames that see the mark whole is used).
      reset_missed();
      window_.clear();
      hidden_by_ =
          best_seen->partly_hidden ? best_seen->hidden_by : kNotJudgedWhole + best_seen->floor.why;
      if (hidden_by_robot(hidden_by_)) hidden_by_robot_ = true;
      hidden_at_m_ = seen.target->point_m;
      if (++hidden_frames_ < settings_.frames) return SkillResult::running();
      return look_from_another_pose(t, model, seen.target->point_m);
    }
    if (mapped) {
      Sample sample{seen.target->point_m, std::nullopt};
      if (best_seen != nullptr)
        sample.detection = Seen{best_seen->pixel_count, best_seen->centre_px,
                                best_seen->floor.whole ? best_seen->floor.size_m : 0.0};
      window_.push_back(sample);
      seen_whole_ = true;
      if (static_cast<int>(window_.size()) > settings_.frames) window_.pop_front();
      reset_missed();
      if (!seen.detections.empty())
        t.blackboard.set(skills::key::kPixel, seen.detections.front().centre_px);
    } else if (++missed_ >= settings_.max_missed_frames) {
      // Moved away from a pose that saw the mark partly hidden, and not mapped here: this pose
      // does not help either.
      if (!tried_.empty()) {
        reset_missed();
        return look_from_another_pose(t, model, hidden_at_m_);
      }
      if (at_fixed_pose_ != nullptr) {
        // A head held short of the pose (e.g. by a box in front of the chest) maps nothing where
        // the mapper maps only at its poses: say so rather than blame the mark.
        const HeadAngles measured = head_angles(t.tick.sensors.joint_rad);
        const bool held_short = !same_pose(measured, *at_fixed_pose_, kHeadHeldShortRad);
        const std::string stopped = fmt::format(
            "the head stopped at ({:.2f}, {:.2f}, {:.2f}) rad, short of it "
            "(something in its way?)",
            measured.tilt_rad, measured.pan_rad, measured.nod_rad);
        const std::string pose = fmt::format(
            "the locate pose ({:.2f}, {:.2f}, {:.2f}) rad in {} frames", at_fixed_pose_->tilt_rad,
            at_fixed_pose_->pan_rad, at_fixed_pose_->nod_rad, missed_);
        // Detected there but not mapped: outside the poses' region. Not detected at all: the
        // mapper's last word came from another view, and is quoted as such.
        const std::string why =
            missed_detected_ > 0
                ? "the mark is not mapped from " + pose + ": " +
                      (held_short ? stopped : "it lies outside the region the locate poses cover")
                : "the mark is not detected from " + pose + (held_short ? ": " + stopped : "");
        const char* mapper_said =
            missed_detected_ > 0 ? " (the mapper: " : " (the mapper, when it last saw it: ";
        outside_poses_why_ =
            why + (not_mapped_why_.empty() ? "" : mapper_said + not_mapped_why_ + ")");
        if (aim_) {
          // The pose was chosen for the search's point, which is off the mark's centre when the
          // sweep saw only part of it (at the image edge): the next locate poses nearest it may
          // see it (max_view_changes bounds the tries; then `unreachable` with this reason).
          reset_missed();
          hidden_by_.clear();
          hidden_at_m_ = last_mapped_m_ ? *last_mapped_m_ : *aim_;
          return look_from_another_pose(t, model, hidden_at_m_);
        }
        return SkillResult::failed("unreachable", outside_poses_why_);
      }
      if (last_mapped_m_) {
        // Mapped here before (e.g. before centring), not detected now: the head move may have
        // brought a part of the robot in front of it (a shape detector then rejects what is
        // left). Look from another pose, as for a partly hidden mark, rather than search again.
        reset_missed();
        hidden_by_.clear();
        hidden_at_m_ = *last_mapped_m_;
        return look_from_another_pose(t, model, hidden_at_m_);
      }
      if (aim_ && !from_located_ && !aim_reachable_) {
        // The nearest of a sweep that saw nothing reachable, not seen again: another sweep
        // would see the same (before, such an episode swept again until its time limit).
        return SkillResult::failed(
            "unreachable",
            fmt::format("the search's candidate at ({:.3f}, {:.3f}) m, judged out of reach, is "
                        "not kept by the floor check within {:.0f} mm of it in {} frames; the "
                        "search saw nothing reachable",
                        aim_->x(), aim_->y(), settings_.aim_radius_m * 1000.0, missed_));
      }
      if (aim_ && !from_located_) {
        // The search's choice, judged reachable, is not the mark seen from here (e.g. a red patch
        // larger than the mark, glimpsed partly in the sweep): the next search passes over it.
        rule_out_aim(t);
        return SkillResult::failed(
            "lost", fmt::format("nothing the floor check keeps as the mark within {:.0f} mm of the "
                                "search's candidate at ({:.3f}, {:.3f}) m in {} frames; the next "
                                "search passes over it",
                                settings_.aim_radius_m * 1000.0, aim_->x(), aim_->y(), missed_));
      }
      return SkillResult::failed(
          "lost", "the mark was not mapped in " + std::to_string(missed_) + " frames");
    }
    if (static_cast<int>(window_.size()) < settings_.frames) return SkillResult::running();
    if (const std::optional<std::string> unsteady = how_unsteady()) {
      // Not averaged yet: the next frame replaces the oldest (the window slides).
      if (!unsteady_since_s_) unsteady_since_s_ = t.time_in_state_s;
      if (t.time_in_state_s - *unsteady_since_s_ <= settings_.max_unsteady_s)
        return SkillResult::running();
      char why[96];
      std::snprintf(why, sizeof why, " for %.1f s (max_unsteady_s %.1f)",
                    t.time_in_state_s - *unsteady_since_s_, settings_.max_unsteady_s);
      return SkillResult::failed(
          "unsteady", "the detected mark does not hold still with the head still: " + *unsteady +
                          why + "; something moves over or near the mark, or the mark moves");
    }

    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> located;
    std::pair<double, double> sizes{1e9, 0.0};  // smallest and largest size on the floor
    for (const Sample& f : window_) {
      target += f.point_m;
      located.push_back(f.point_m);
      if (f.detection && f.detection->floor_size_m > 0.0) {
        sizes = {std::min(sizes.first, f.detection->floor_size_m),
                 std::max(sizes.second, f.detection->floor_size_m)};
      }
    }
    target /= static_cast<double>(window_.size());
    const JointVector& measured = t.tick.sensors.joint_rad;
    const skills::PawDecision d =
        skills::decide_paw(model, t.tick.stages, measured, target, settings_.margin_m, path_,
                           settings_.keep_paw ? t.blackboard.find(skills::key::kLeg) : nullptr);
    // Re-locating (keep_paw), a failed decision leaves the first location on the blackboard, so
    // the behaviour may still reach with it.
    if (!settings_.keep_paw || d.leg) {
      // A re-location: how far it moves the mark from the previous location carried along with
      // the standing feet (reach_paw counts it in the uncertainty of its success check).
      double change_m = 0.0;
      const Eigen::Vector3d* before = t.blackboard.find(skills::key::kTarget);
      const auto* feet_before = t.blackboard.find(skills::key::kFeetAtLocate);
      if (settings_.keep_paw && d.leg && before != nullptr && feet_before != nullptr) {
        const Eigen::Vector3d carried = skills::reanchor_to_standing_feet(
            *before, *feet_before, skills::paw_contacts(model, measured), *d.leg);
        change_m = (target - carried).head<2>().norm();
      }
      t.blackboard.set(skills::key::kRelocateChange, change_m);
      t.blackboard.set(skills::key::kTarget, target);
      t.blackboard.set(skills::key::kTargetSpread, skills::target_spread_m(located));
      t.blackboard.set(skills::key::kFeetAtLocate, skills::paw_contacts(model, measured));
      t.blackboard.set(skills::key::kChoiceReason, d.reason);
    }
    char where[128];
    if (sizes.second > 0.0) {
      std::snprintf(where, sizeof where,
                    "mark at (%.3f, %.3f) m (%.1f..%.1f mm on the floor): ", target.x(), target.y(),
                    1e3 * sizes.first, 1e3 * sizes.second);
    } else {
      std::snprintf(where, sizeof where, "mark at (%.3f, %.3f) m: ", target.x(), target.y());
    }
    if (!d.leg) return SkillResult::failed("unreachable", where + d.reason);
    t.blackboard.set(skills::key::kLeg, *d.leg);
    t.blackboard.set(skills::key::kSolver, d.solver);
    t.blackboard.set(skills::key::kPath, path_);
    return SkillResult::succeeded(where + d.reason);
  }

 protected:
  void on_configure(const ParamSet& p) override {
    (void)skills::robot_of(*this);
    settings_ = settings_schema().fill(p);
    const auto& poses = settings_.locate_poses_rad;
    if (poses.size() % 3 != 0) {
      throw PluginError("locate_mark: locate_poses_rad needs tilt, pan, nod triples (" +
                        std::to_string(poses.size()) + " numbers given)");
    }
    poses_.clear();
    for (std::size_t i = 0; i + 2 < poses.size(); i += 3)
      poses_.push_back(HeadAngles{poses[i], poses[i + 1], poses[i + 2]});
    path_.lift_m = settings_.lift_m;
    path_.press_m = settings_.press_m;
  }
  void on_activate() override {
    aim_.reset();
    aim_read_ = false;
    aimed_ = false;
    window_.clear();
    unsteady_since_s_.reset();
    reset_missed();
    centring_ = settings_.centre_tolerance_px > 0.0;
    moves_ = 0;
    head_move_.reset();
    head_move_s_ = 0.0;
    at_fixed_pose_ = nullptr;
    poses_resolved_ = !settings_.locate_poses_rad.empty();
    hidden_frames_ = 0;
    hidden_by_.clear();
    tried_.clear();
    last_mapped_m_.reset();
    not_mapped_why_.clear();
    maps_off_poses_ = false;
  }

 private:
  /// A measured head farther than this from the pose it was sent to is held short of it: five
  /// times the lookup tables' default head_tolerance_rad, within which a settled head maps.
  static constexpr double kHeadHeldShortRad = 0.05;

  /// Starts the head's move from `now` to `goal` (1 s trajectory); the frames missed at the pose
  /// it moves to are counted afresh.
  void move_head(const RobotModel& model, const JointVector& now, const JointVector& goal,
                 const SkillTick& t) {
    head_move_ = JointTrajectory(model, now, goal, head_joints(), 1.0);
    head_move_s_ = t.time_in_state_s;
    missed_detected_ = 0;
  }

  static bool same_pose(const HeadAngles& a, const HeadAngles& b, double tolerance_rad) {
    return std::fabs(a.tilt_rad - b.tilt_rad) < tolerance_rad &&
           std::fabs(a.pan_rad - b.pan_rad) < tolerance_rad &&
           std::fabs(a.nod_rad - b.nod_rad) < tolerance_rad;
  }

  /// This frame's perception narrowed to the chosen candidate: the plausible detections whose
  /// floor point (the floor check's outline centroid, else the ray through the centre onto the
  /// measured stance's floor) lies within aim_radius_m of aim_, nearest first, and the target the
  /// nearest one maps to (the scheduler's when it is its best detection).
  const Perception& around_aim(const SkillTick& t, const RobotModel& model) {
    const Perception& all = t.tick.perception;
    narrowed_ = Perception{};
    narrowed_.frame = all.frame;
    if (all.frame == nullptr) return narrowed_;
    const ViewGeometry view = view_geometry(model, t.tick.sensors.joint_rad, all.frame->head);
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t i = 0; i < all.detections.size(); ++i) {
      const Detection& d = all.detections[i];
      const std::optional<Eigen::Vector3d> p = skills::detection_floor_point(model, view, d);
      if (!p) continue;
      const double dist = (*p - *aim_).head<2>().norm();
      if (dist <= settings_.aim_radius_m) near.emplace_back(dist, i);
    }
    std::sort(near.begin(), near.end());
    for (const auto& [dist, i] : near) narrowed_.detections.push_back(all.detections[i]);
    if (near.empty()) return narrowed_;
    if (near.front().second == 0) {
      narrowed_.target = all.target;
    } else if (const FloorMapper* mapper = t.tick.stages.mapper()) {
      narrowed_.target = mapper->to_floor(narrowed_.detections.front().centre_px, view);
    }
    return narrowed_;
  }

  /// The mark is partly hidden from the current head pose: move the head to a pose not tried yet
  /// that is predicted to see it whole (a re-aim with look_at at another nod, which moves the
  /// camera; then the fixed locate poses, nearest first), or give up. A re-aimed pose the mapper
  /// cannot map from (lookup tables are built for the locate poses only) fails by missed frames
  /// and counts as tried.
  SkillResult look_from_another_pose(SkillTick& t, const RobotModel& model,
                                     const Eigen::Vector3d& seen_m) {
    const JointVector now = skills::commanded_joints(t);
    const HeadAngles here = head_angles(now);
    tried_.push_back(here);
    hidden_frames_ = 0;
    window_.clear();
    unsteady_since_s_.reset();
    // What kept it from being located whole: what hid it last, or the detector losing it.
    const auto not_whole = [&] {
      if (hidden_by_.empty()) return std::string("the mark, seen before, is not detected");
      if (hidden_by_.rfind(kNotJudgedWhole, 0) == 0)
        return "the detected region is not judged the whole mark (" +
               hidden_by_.substr(std::string(kNotJudgedWhole).size()) + ")";
      return "the mark is partly hidden by " +
             (hidden_by_robot(hidden_by_)
                  ? "the robot (" + hidden_by_.substr(kHiddenByRobotPrefix.size()) + ")"
                  : "the " + hidden_by_);
    };
    if (static_cast<int>(tried_.size()) > settings_.max_view_changes) {
      return give_up(t, not_whole() + " from each of the " + std::to_string(tried_.size()) +
                            " head poses tried (max_view_changes " +
                            std::to_string(settings_.max_view_changes) + ")");
    }
    auto tried = [&](const HeadAngles& h, double tolerance_rad) {
      return std::any_of(tried_.begin(), tried_.end(),
                         [&](const HeadAngles& x) { return same_pose(x, h, tolerance_rad); });
    };
    const JointVector& legs = t.tick.sensors.joint_rad;
    std::optional<HeadAngles> next;
    // Where the mapper maps off the locate poses (calibration): re-aims (look_at with nods over
    // the nod limits), then a grid over the head limits; the candidate predicted to see the mark
    // whole that is nearest the current pose (largest joint difference).
    if (poses_.empty() || maps_off_poses_) {
      std::vector<HeadAngles> candidates;
      const JointLimits& nod = model.limits(JointId::head_nod);
      const JointLimits& tilt = model.limits(JointId::head_tilt);
      const JointLimits& pan = model.limits(JointId::head_pan);
      auto spread = [](const JointLimits& l, int i, int n) {
        return l.min_rad + (l.max_rad - l.min_rad) * i / (n - 1);
      };
      // The config's mark model's, else the zone's default mark's (a 40 mm square at any yaw).
      const MarkModel* mark = t.tick.stages.mark_model();
      const double radius = mark != nullptr
                                ? mark->circumradius_m()
                                : 0.5 * std::sqrt(2.0) * skills::ReachZoneOptions{}.mark_size_m;
      // The zone's own candidates first (a cell the zone counts as seen whole is seen from one
      // of them), then re-aims from here and a grid over the head limits.
      const std::vector<HeadAngles> zone_views =
          skills::whole_view_candidates(model, seen_m, {}, here);
      candidates = zone_views;
      for (int i = 0; i < kReaimNods; ++i)
        candidates.push_back(look_at(model, seen_m, here, spread(nod, i, kReaimNods)));
      for (int a = 0; a < 7; ++a)
        for (int b = 0; b < 9; ++b)
          for (int c = 0; c < kReaimNods; ++c)
            candidates.push_back(
                HeadAngles{spread(tilt, a, 7), spread(pan, b, 9), spread(nod, c, kReaimNods)});
      // How far the head moves to `h`: its largest joint difference.
      const auto move_rad = [&](const HeadAngles& h) {
        return std::max({std::fabs(h.tilt_rad - here.tilt_rad), std::fabs(h.pan_rad - here.pan_rad),
                         std::fabs(h.nod_rad - here.nod_rad)});
      };
      double best = 1e9;
      for (const HeadAngles& h : candidates) {
        if (tried(h, 0.02)) continue;
        const double d = move_rad(h);
        if (d >= best || !skills::sees_disc_whole(model, legs, h, seen_m, radius)) continue;
        best = d;
        next = h;
      }
      // None predicted to see it whole: the centre of a partly hidden mark is biased toward its
      // visible part, so near the zone's edge the prediction can miss a pose that works. Try
      // the zone's candidates anyway (nearest first; max_view_changes bounds the tries).
      if (!next) {
        best = 1e9;
        for (const HeadAngles& h : zone_views) {
          if (tried(h, 0.02)) continue;
          const double d = move_rad(h);
          if (d < best) {
            best = d;
            next = h;
          }
        }
      }
    }
    // The fixed locate poses, nearest the mark first.
    if (!next && !poses_.empty()) {
      const HeadAngles aim = look_at(model, seen_m, here, here.nod_rad);
      for (const HeadAngles& h : poses_) {
        if (tried(h, 1e-3)) continue;
        if (!next || std::hypot(h.tilt_rad - aim.tilt_rad, h.pan_rad - aim.pan_rad) <
                         std::hypot(next->tilt_rad - aim.tilt_rad, next->pan_rad - aim.pan_rad)) {
          next = h;
          at_fixed_pose_ = &h;
        }
      }
    }
    if (!next) return give_up(t, not_whole() + " from every head pose locate may use");
    JointVector goal = now;
    set_head_angles(goal, *next);
    move_head(model, now, goal, t);
    centring_ = false;
    return SkillResult::running();
  }

  /// Puts the search's candidate on search.ruled_out_m: the next search passes over it.
  void rule_out_aim(SkillTick& t) const {
    std::vector<Eigen::Vector3d> ruled_out;
    if (const auto* before = t.blackboard.find(skills::key::kRuledOut)) ruled_out = *before;
    ruled_out.push_back(*aim_);
    t.blackboard.set(skills::key::kRuledOut, ruled_out);
  }

  /// No head pose left to see it whole from. A mark the robot hid, or one seen whole in some
  /// frame, is `unreachable` (it is there). The search's choice it judged reachable that was
  /// never judged the whole mark and never hidden by the robot (a part of a larger red thing
  /// glimpsed at the image edge in the sweep, say) is `lost` and ruled out: the next search passes
  /// over it and may find the mark (before, such a glimpse ended the episode `unreachable` with
  /// the mark in reach). A choice the search judged out of reach stays `unreachable`: it was the
  /// nearest of a full sweep that saw nothing reachable, and another sweep costs its time again.
  SkillResult give_up(SkillTick& t, const std::string& why) const {
    // Not mapped from the first locate pose, nor detected from the others tried.
    if (!outside_poses_why_.empty() && !seen_whole_ && hidden_by_.empty())
      return SkillResult::failed("unreachable", outside_poses_why_ + "; " + why);
    if (!aim_reachable_ || seen_whole_ || hidden_by_robot_)
      return SkillResult::failed("unreachable", why);
    rule_out_aim(t);
    return SkillResult::failed(
        "lost",
        fmt::format("{}; never judged the whole mark, so the search's candidate at ({:.3f}, "
                    "{:.3f}) m is not taken for it: the next search passes over it",
                    why, aim_->x(), aim_->y()));
  }

  /// Why the frames in window_ do not hold still (steady_count_ratio, steady_centre_px), or none.
  /// Frames without a detection (a mapper fed directly, in tests) say nothing either way.
  std::optional<std::string> how_unsteady() const {
    double count = 0.0;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    int n = 0;
    for (const Sample& f : window_) {
      if (!f.detection) continue;
      count += f.detection->pixel_count;
      centre += f.detection->centre_px;
      ++n;
    }
    if (n < 2) return std::nullopt;
    count /= n;
    centre /= n;
    double count_off = 0.0, centre_off_px = 0.0;
    for (const Sample& f : window_) {
      if (!f.detection) continue;
      count_off =
          std::max(count_off, std::fabs(f.detection->pixel_count - count) / std::max(count, 1.0));
      centre_off_px = std::max(centre_off_px, (f.detection->centre_px - centre).norm());
    }
    const bool count_moves =
        settings_.steady_count_ratio > 0.0 && count_off > settings_.steady_count_ratio;
    const bool centre_moves =
        settings_.steady_centre_px > 0.0 && centre_off_px > settings_.steady_centre_px;
    if (!count_moves && !centre_moves) return std::nullopt;
    char why[224];
    std::snprintf(why, sizeof why,
                  "over its last %d frames the pixel count is up to %.1f %% off their mean "
                  "(steady_count_ratio %.1f %%) and the centre up to %.2f px (steady_centre_px "
                  "%.2f)",
                  n, 100.0 * count_off, 100.0 * settings_.steady_count_ratio, centre_off_px,
                  settings_.steady_centre_px);
    return std::string(why);
  }

  /// hidden_by_ of a region the floor check did not judge the whole mark, before its reason.
  static constexpr const char* kNotJudgedWhole = "not judged whole: ";

  static constexpr int kReaimNods = 5;  ///< nod angles considered, evenly over the nod limits
  /// Where the ray through `pixel` meets the floor of the current stance (head-chain geometry).
  static std::optional<Eigen::Vector3d> kinematic_floor_point(const RobotModel& model,
                                                              const JointVector& joints,
                                                              const Eigen::Vector2d& pixel) {
    const ViewGeometry v = view_geometry(model, joints, head_angles(joints));
    return ray_floor_point(v, v.camera.axes * pixel_ray(model.camera().intrinsics(), pixel));
  }

  LocateMarkSettings settings_;
  std::vector<HeadAngles> poses_;  ///< locate_poses_rad, else the mapper's fixed_head_poses()
  bool poses_resolved_ = false;    ///< poses_ is set for this activation
  bool centring_ = true;
  const HeadAngles* at_fixed_pose_ = nullptr;  ///< the locate pose the head is at (or going to)
  int moves_ = 0;
  std::optional<JointTrajectory> head_move_;
  double head_move_s_ = 0.0;
  skills::ReachPathRequest path_;
  /// A detection's pixel count and centre, as a look's frame saw it, and its size on the floor
  /// (the floor check's, 0 when it did not judge it whole).
  struct Seen {
    int pixel_count;
    Eigen::Vector2d centre_px;
    double floor_size_m;
  };
  /// One mapped frame of a look: its floor point and the detection (none when the frame came
  /// with no detection).
  struct Sample {
    Eigen::Vector3d point_m;
    std::optional<Seen> detection;
  };
  std::deque<Sample> window_;  ///< the last `frames` mapped frames seen whole at this head pose
  std::optional<double> unsteady_since_s_;  ///< when window_ first held `frames` unsteady frames
  int missed_ = 0;
  /// Of the missed_ frames since the last head move, those with a detection (not mapped).
  int missed_detected_ = 0;
  void reset_missed() {
    missed_ = 0;
    missed_detected_ = 0;
  }
  int hidden_frames_ = 0;  ///< frames at this pose whose best mark was partly hidden
  std::string hidden_by_;  ///< what hid it last
  Eigen::Vector3d hidden_at_m_ = Eigen::Vector3d::Zero();  ///< where it was mapped then
  std::optional<Eigen::Vector3d> last_mapped_m_;  ///< the last mapped target of this activation
  std::string not_mapped_why_;     ///< the mapper's reason the last time it did not map the mark
  bool maps_off_poses_ = false;    ///< the mapper mapped the mark away from the locate poses
  std::vector<HeadAngles> tried_;  ///< head poses that saw the mark only partly hidden
  bool seen_whole_ = false;        ///< a frame of this activation was averaged (seen whole)
  bool hidden_by_robot_ = false;   ///< a frame of this activation saw it partly hidden by the robot
  std::optional<Eigen::Vector3d> aim_;  ///< the one to locate (search.aim_m, or the located mark)
  bool aim_read_ = false;               ///< aim_ is set for this activation
  bool from_located_ = false;           ///< aim_ is the mark located before (keep_paw)
  bool aim_reachable_ = false;          ///< aim_ is the search's choice, judged reachable there
  std::string outside_poses_why_;       ///< set: the aim was not mapped from the first locate pose
  bool aimed_ = false;                  ///< the head was turned to aim_ if it was not in view
  Perception narrowed_;                 ///< around_aim's result for this tick
};

}  // namespace
}  // namespace pawprint::locate_mark

PAWPRINT_REGISTER_PLUGIN(pawprint::Skill, pawprint::locate_mark::LocateMark, "locate_mark");
