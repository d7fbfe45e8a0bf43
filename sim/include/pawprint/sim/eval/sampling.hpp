// SPDX-License-Identifier: Apache-2.0
// `pawprint eval`'s sampling: the sampling region (a small validated YAML, configs/eval/*.yaml),
// the episode spec drawn from (seed, index, region) — where the mark goes, whether it is
// reachable, and the world variation (floor, lighting, distractors) — and the world variant built
// from it. The report is statistics.hpp (summaries broken down by configuration and by variation,
// the reach mission's targets of docs/background.md §10, merge) and report.hpp (episode records,
// Markdown).
//
// Every draw depends only on (seed, index): shards, reruns and every configuration of one run
// see the same episodes. Marks and variations use separate random streams, so turning a
// variation on does not move the marks.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "pawprint/core/diagnostics.hpp"
#include "pawprint/sim/world.hpp"
#include "pawprint/skills/reach_zone.hpp"

namespace pawprint::sim {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double draw(double unit) const { return lo + unit * (hi - lo); }  ///< unit in [0, 1)
};

/// `reachable: {zone: {posture: P, cell_mm: C, mark_size_m: S}}`: the reachable marks are drawn
/// from the reach zone (reach_zone.hpp) of posture P of the config's robot description, computed
/// once per config at the start of the eval with that config's reach instances.
struct ZoneReference {
  std::string posture;
  double cell_m = 0.0025;
  double mark_size_m = 0.0;  ///< 0: the size of the world's first mark
  /// Where `posture` is written (file, line, column, key path): errors about it point there.
  Diagnostic where;
};

/// Where `pawprint eval` places marks and distractors (world frame, robot at the origin facing
/// +x; |y| bands are mirrored to both sides).
struct SamplingRegion {
  std::filesystem::path source;  ///< the file it came from ("" for the defaults)
  /// Set: reachable marks come from the computed zone (and reach_x_m/reach_abs_y_m are unused).
  std::optional<ZoneReference> zone;
  Interval reach_x_m{0.100, 0.106};  ///< reachable band (seen and reached by the reach stance)
  Interval reach_abs_y_m{0.042, 0.055};
  /// Share of marks drawn just outside the usable zone of both paws (within near_miss_within_m
  /// of a usable cell, in none): the hardest `unreachable` cases. Only with a zone (default 0.15).
  double near_miss_share = 0.0;
  double near_miss_within_m = 0.03;
  Interval far_x_m{0.28, 0.36};  ///< out-of-reach band: the right outcome there is `unreachable`
  Interval far_abs_y_m{0.0, 0.08};
  Interval mark_yaw_rad{0.0, 1.5707963267948966};
  Interval distractor_x_m{0.12, 0.40};  ///< where distractors may go (ahead of the paws)
  Interval distractor_abs_y_m{0.0, 0.20};
  /// Gap kept between a distractor and the mark, and between a distractor and each foot.
  double distractor_clearance_m = 0.02;
};

/// Reads and validates a region file; errors (file:line, key, valid values) go to `diagnostics`.
std::optional<SamplingRegion> load_sampling_region(const std::filesystem::path& file,
                                                   Diagnostics& diagnostics);
std::optional<SamplingRegion> load_sampling_region_text(const std::string& text,
                                                        const std::string& file_label,
                                                        Diagnostics& diagnostics);
/// configs/eval/reach_mark.yaml of the source tree (found like the robot description).
std::filesystem::path default_sampling_region_path();

/// Which parts of the world vary per episode. None: the config's world as is.
struct WorldVariations {
  bool floor = false;
  bool lighting = false;
  bool distractors = false;
  /// Things of the mark's colour that are not the mark: red and red-orange balls and boxes, red
  /// floor patches too small or too large for the mark (issue 19; the floor check's cases).
  bool red_things = false;
  /// A second mark, a copy of the world's first (shape, size, colour): beside half the zone marks
  /// reachable too (either may be touched), else out of reach of both paws (issue 19: the mark
  /// seen first is not the one to touch when the other is reachable).
  bool second_marks = false;
  bool any() const { return floor || lighting || distractors || red_things || second_marks; }
  std::string to_string() const;  ///< "floor,lighting" / "none"
};
/// The name prefix of the red things' distractors (the report tells them apart by it).
inline constexpr const char* kRedThingPrefix = "eval_red_thing_";
/// The name prefix of the second marks (marks of the world, after its first).
inline constexpr const char* kSecondMarkPrefix = "eval_second_mark_";
/// How far inside the zone a reachable second mark lies (every point this far around its centre
/// is usable): a margin, since the eval judges only the first mark in the stance the robot
/// really stands in (the second is laid by it, but not judged).
inline constexpr double kSecondMarkInsideM = 0.010;
/// Parses "floor,lighting,distractors,red_things" (any subset), "all" (every one) or "none";
/// throws std::invalid_argument naming the valid words.
WorldVariations parse_world_variations(const std::string& list);

/// The floors and lighting presets a variation chooses from (name → world parts).
const std::vector<std::pair<std::string, Floor>>& variation_floors();
const std::vector<std::pair<std::string, Lighting>>& variation_lightings();

/// What a mark is: inside the reachable region (zone or band; expected `succeeded`), just outside
/// the zone (`near_miss`), or in the far band (`far`); both expected `unreachable`.
enum class MarkKind { zone, near_miss, far };
std::string mark_kind_name(MarkKind kind);

/// A reach zone prepared for drawing marks: the zone (floor coordinates of its stance), the
/// offset to the world frame, each paw's usable cells and the medians that split them into
/// quarters, and the candidate cells of the near-miss band.
struct SamplingZone {
  skills::ReachZone zone;
  /// world (x, y) = zone floor (x, y) + world_offset_m: the robot starts at the world origin and
  /// the posture transition keeps the front paws planted (zone_world_offset).
  Eigen::Vector2d world_offset_m = Eigen::Vector2d::Zero();
  struct Paw {
    std::vector<Eigen::Vector2d> usable;  ///< centres of the usable cells, floor coordinates
    double median_x_m = 0.0;              ///< the quarters' split: front (x >= it) / back
    double median_abs_y_m = 0.0;          ///< outer (|y| >= it) / inner
  };
  std::array<Paw, 2> paws;  ///< LF, RF
  double near_miss_within_m = 0.03;
  std::vector<Eigen::Vector2d> near_cells;  ///< grid cells (centres) that may hold near misses
  double near_cell_m = 0.0;                 ///< their size
  /// Usable by either paw (the cell the point falls in has kUsable).
  bool usable(const Eigen::Vector2d& floor_m) const;
  /// Distance from the point to the nearest usable cell (its square); infinity if none.
  double distance_to_usable_m(const Eigen::Vector2d& floor_m) const;
  /// The quarter of paw `paw` (0 LF, 1 RF) a floor point is in: "front_outer", "front_inner",
  /// "back_outer" or "back_inner" (statistics.hpp: zone_quarter_names).
  std::string quarter(std::size_t paw, const Eigen::Vector2d& floor_m) const;
};
/// Prepares a computed zone; throws std::invalid_argument if no cell of either paw is usable.
SamplingZone prepare_sampling_zone(skills::ReachZone zone, const Eigen::Vector2d& world_offset_m,
                                   double near_miss_within_m);
/// The flags of the cell of `paw` a floor point falls in (0 outside its grid).
std::uint8_t zone_cell_at(const skills::PawZone& paw, const Eigen::Vector2d& floor_m);
/// world − floor: the mean of the front paws' world (x, y) at the start (`start_feet_m`, Leg
/// order) minus the mean of the zone's two front contacts.
Eigen::Vector2d zone_world_offset(const skills::ReachZone& zone,
                                  const std::vector<Eigen::Vector2d>& start_feet_m);

struct EpisodeSpec {
  int index = 0;
  bool reachable = true;  ///< expected outcome: succeeded (else unreachable)
  MarkKind kind = MarkKind::zone;
  std::string quarter;  ///< zone marks drawn from a zone: its quarter; else ""
  Eigen::Vector2d mark_m = Eigen::Vector2d::Zero();
  double mark_yaw_rad = 0.0;
  std::uint64_t sim_seed = 1;  ///< the simulator's noise seed for this episode
  std::string floor;           ///< name in variation_floors(), "" = the config's floor
  std::string lighting;        ///< name in variation_lightings(), "" = the config's lighting
  Eigen::Vector3d light_direction_m = Eigen::Vector3d::Zero();  ///< set with `lighting`
  std::vector<Distractor> distractors;                          ///< added to the config's
  /// Second marks: copies of the world's first mark (its size as sampled), out of reach or,
  /// beside a zone mark, reachable too.
  struct SecondMark {
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< world
    double yaw_rad = 0.0;
    double size_m = 0.04;
    bool reachable = false;  ///< inside the zone (kSecondMarkInsideM from its edge)
  };
  std::vector<SecondMark> second_marks;
};

/// A zone or near-miss mark judged against the stance the robot actually stood in: the zone is
/// a property of the stance, and the robot may not stand where the sampling assumed it
/// (world_offset_m): the transition into the stance lets the planted front paws creep a few
/// millimetres, and a ball or box under its lowered head can turn it by several degrees. The
/// mark's floor point follows from the rigid motion (yaw about the vertical, then offset) that
/// takes the zone's front contacts onto `front_paws_world_m` (ground truth, LF, RF:
/// EpisodeResult::front_paws_at_locate_m, else front_paws_in_stance_m); kind, reachable and
/// quarter follow from the zone there. Far marks keep their kind.
struct StanceJudgement {
  EpisodeSpec spec;  ///< kind, reachable, quarter as judged in the stance
  MarkKind drawn_as = MarkKind::zone;
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  ///< mid-paw world − mid-paw zone
  double yaw_rad = 0.0;                                ///< the stance's turn against the zone's
  Eigen::Vector2d floor_m = Eigen::Vector2d::Zero();   ///< the mark, zone floor coordinates
  double zone_distance_m = 0.0;  ///< to the nearest usable cell (0 inside the zone)
};
StanceJudgement judge_in_stance(const EpisodeSpec& spec, const SamplingZone& zone,
                                const std::array<Eigen::Vector2d, 2>& front_paws_world_m);

/// Where a person lays the drawn mark by the robot standing with its front paws at
/// `front_paws_world_m`: at the same place relative to them as the drawn mark (spec.mark_m, yaw)
/// is to the zone's front contacts put at world_offset_m, moved and turned with the paws (the
/// inverse of judge_in_stance's motion). The posture transition moves the front paws (4.3 mm
/// back in the median in the reach stance), so without this every mark lies that far forward of
/// the zone the robot really has. Returns the world position and yaw.
std::pair<Eigen::Vector2d, double> lay_in_stance(
    const EpisodeSpec& spec, const SamplingZone& zone,
    const std::array<Eigen::Vector2d, 2>& front_paws_world_m);
/// The same for any mark drawn at world `drawn_m` with `yaw_rad` (a second mark).
std::pair<Eigen::Vector2d, double> lay_in_stance(
    const Eigen::Vector2d& drawn_m, double yaw_rad, const SamplingZone& zone,
    const std::array<Eigen::Vector2d, 2>& front_paws_world_m);

/// The episode `index` of a run with `seed`. `feet_m`: where the paws stand (world x, y) at the
/// start, kept clear of distractors. `unreachable_share`: the far marks' share; the region's
/// near_miss_share is the near misses'. A region with a zone reference needs `zone` (its computed
/// zone; std::invalid_argument otherwise): zone marks are uniform over the usable cells of both
/// paws, near misses uniform over the band around them.
EpisodeSpec sample_episode(std::uint64_t seed, int index, const SamplingRegion& region,
                           double unreachable_share, const WorldVariations& variations,
                           const std::vector<Eigen::Vector2d>& feet_m, double mark_size_m,
                           const SamplingZone* zone = nullptr);

/// Where the paws stand (world x, y) at the start of `config`'s world, and the size of its first
/// mark: what sample_episode keeps distractors clear of. Throws ConfigError for a bad config and
/// std::invalid_argument naming the config if it is not on the simulator or its world has no
/// mark.
struct StartGeometry {
  std::vector<Eigen::Vector2d> feet_m;
  double mark_size_m = 0.04;
};
StartGeometry start_geometry(const std::filesystem::path& config);

/// The region's zone for `config`: its robot description's posture `region.zone->posture`, its
/// reach instances (solvers_of the loaded pipeline), the region's cell size and the mark size (the
/// world's first mark unless given), offset to the world with `start`. Throws ConfigError
/// (file:line:col of the reference, the postures that exist) if the description has no such
/// posture, std::invalid_argument if the zone is empty or the region has no zone reference.
SamplingZone sampling_zone_for(const std::filesystem::path& config, const SamplingRegion& region,
                               const StartGeometry& start);

/// Episode `index` belongs to shard I of N when index % N == I: the shards partition the run.
bool in_shard(int index, int shard, int shards);

/// `base` with the spec's floor, lighting and extra distractors (the mark itself is placed by
/// run_episode through EpisodeOptions::mark_position_m).
World world_variant(const World& base, const EpisodeSpec& spec);

/// The spec's variation as recorded in the report ({floor, lighting, light_direction,
/// distractors: [{name, kind, colour, size_m, position_m}]}).
nlohmann::json variation_json(const EpisodeSpec& spec);

}  // namespace pawprint::sim
