// SPDX-License-Identifier: Apache-2.0
// The stance search: postures built by the exact leg IK with the four feet on one floor plane
// (body height, pitch, where the front and hind paws stand), kept if inside the joint limits and
// the balance margin, ranked by the smaller of the two front paws' usable reach zone
// (reach_zone.hpp): coarse cells over every candidate, then the best few again at fine cells,
// among those the robot can get into without dragging a foot (posture_transition.hpp).
// `pawprint reach-zone --search` runs it.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/skills/posture_transition.hpp"
#include "pawprint/skills/reach_zone.hpp"

namespace pawprint::skills {

/// One stance's parameters (SI; floor coordinates of the stance, stance.hpp).
struct StanceParams {
  double body_height_m = 0.09;  ///< body origin above the floor
  double pitch_rad = 0.1;       ///< nose down
  double front_x_m = 0.04;      ///< front contacts ahead of their J1 anchor (floor x)
  double front_out_m = 0.0;     ///< front contacts outward of the zero pose's ball (J2 follows)
  double hind_x_m = 0.04;       ///< hind contacts behind the body origin (floor x, positive)
};

/// The posture of `params`: each ball centre one ball radius above its floor point, solved by
/// the exact leg IK seeded by `seed`'s legs (head, tail, mouth from `seed`). nullopt with `why`
/// if a leg has no solution inside its limits.
std::optional<JointVector> build_stance(const RobotModel& model, const StanceParams& params,
                                        const JointVector& seed, std::string* why = nullptr);

struct StanceSearchOptions {
  // The default grid (`pawprint reach-zone --search`); the command's --heights-mm, --pitches-rad,
  // --front-x-mm, --front-out-mm and --hind-x-mm replace these lists.
  std::vector<double> body_heights_m{0.075, 0.08, 0.085, 0.09, 0.095, 0.10, 0.105, 0.11};
  std::vector<double> pitches_rad{0.0, 0.05, 0.10, 0.15, 0.20, 0.25};
  std::vector<double> front_x_m{0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08};
  std::vector<double> front_out_m{0.0, 0.01, 0.02};
  std::vector<double> hind_x_m{0.02, 0.04, 0.06, 0.08};
  double balance_margin_m = 0.015;  ///< COM margin inside the four feet's polygon
  double coarse_cell_m = 0.01;
  double fine_cell_m = 0.0025;
  int keep = 5;           ///< how many are re-computed at fine cells and returned
  ReachZoneOptions zone;  ///< the zone's options (cell_m is set per stage)
  /// The posture the robot gets into the stance from (e.g. the description's default): a
  /// stance counts only if the planted-feet transition from it plans (posture_transition.hpp:
  /// no foot dragged). Unset: not checked.
  std::optional<JointVector> transition_from;
  TransitionOptions transition;  ///< that plan's options (go_to_posture's defaults)
  /// Called after each coarse candidate (done, total), e.g. for a progress line.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct StanceResult {
  StanceParams params;
  JointVector joints{};
  double four_foot_margin_m = 0.0;  ///< COM margin in the four feet's polygon
  double coarse_min_usable_cm2 = 0.0;
  std::array<double, 2> usable_cm2{};     ///< LF, RF at fine cells
  std::array<double, 2> reachable_cm2{};  ///< at fine cells
  std::array<double, 2> visible_cm2{};    ///< at fine cells
  std::array<double, 2> shift_m{};        ///< weight shift per front paw
  int transition_stages = 0;              ///< k of the planted transition into it (0: not checked)
  double min_usable_cm2() const { return std::min(usable_cm2[0], usable_cm2[1]); }
};
struct StanceSearch {
  std::size_t candidates = 0;  ///< parameter combinations tried
  std::size_t built = 0;       ///< with an IK solution for every leg
  std::size_t balanced = 0;    ///< and the balance margin
  /// Of the best by the coarse zone, how many were dropped because the planted transition into
  /// them does not plan (StanceSearchOptions::transition_from).
  std::size_t no_transition = 0;
  std::vector<StanceResult> best;  ///< best first (by min_usable_cm2 at fine cells)
};
StanceSearch search_stances(const RobotModel& model, const SolverLookup& solvers,
                            const StanceSearchOptions& options, const JointVector& seed);

}  // namespace pawprint::skills
