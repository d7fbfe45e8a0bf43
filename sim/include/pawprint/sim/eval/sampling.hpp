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
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "pawprint/core/diagnostics.hpp"
#include "pawprint/sim/world.hpp"

namespace pawprint::sim {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double draw(double unit) const { return lo + unit * (hi - lo); }  ///< unit in [0, 1)
};

/// Where `pawprint eval` places marks and distractors (world frame, robot at the origin facing
/// +x; |y| bands are mirrored to both sides).
struct SamplingRegion {
  std::filesystem::path source;      ///< the file it came from ("" for the defaults)
  Interval reach_x_m{0.100, 0.106};  ///< reachable band (seen and reached by the reach stance)
  Interval reach_abs_y_m{0.042, 0.055};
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
  bool any() const { return floor || lighting || distractors; }
  std::string to_string() const;  ///< "floor,lighting" / "none"
};
/// Parses "floor,lighting,distractors" (any subset), "all" or "none"; throws
/// std::invalid_argument naming the valid words.
WorldVariations parse_world_variations(const std::string& list);

/// The floors and lighting presets a variation chooses from (name → world parts).
const std::vector<std::pair<std::string, Floor>>& variation_floors();
const std::vector<std::pair<std::string, Lighting>>& variation_lightings();

struct EpisodeSpec {
  int index = 0;
  bool reachable = true;  ///< expected outcome: succeeded (else unreachable)
  Eigen::Vector2d mark_m = Eigen::Vector2d::Zero();
  double mark_yaw_rad = 0.0;
  std::uint64_t sim_seed = 1;  ///< the simulator's noise seed for this episode
  std::string floor;           ///< name in variation_floors(), "" = the config's floor
  std::string lighting;        ///< name in variation_lightings(), "" = the config's lighting
  Eigen::Vector3d light_direction_m = Eigen::Vector3d::Zero();  ///< set with `lighting`
  std::vector<Distractor> distractors;                          ///< added to the config's
};

/// The episode `index` of a run with `seed`. `feet_m`: where the paws stand (world x, y) at the
/// start, kept clear of distractors.
EpisodeSpec sample_episode(std::uint64_t seed, int index, const SamplingRegion& region,
                           double unreachable_share, const WorldVariations& variations,
                           const std::vector<Eigen::Vector2d>& feet_m, double mark_size_m);

/// Where the paws stand (world x, y) at the start of `config`'s world, and the size of its first
/// mark: what sample_episode keeps distractors clear of. Throws ConfigError for a bad config and
/// std::invalid_argument naming the config if it is not on the simulator or its world has no
/// mark.
struct StartGeometry {
  std::vector<Eigen::Vector2d> feet_m;
  double mark_size_m = 0.04;
};
StartGeometry start_geometry(const std::filesystem::path& config);

/// Episode `index` belongs to shard I of N when index % N == I: the shards partition the run.
bool in_shard(int index, int shard, int shards);

/// `base` with the spec's floor, lighting and extra distractors (the mark itself is placed by
/// run_episode through EpisodeOptions::mark_position_m).
World world_variant(const World& base, const EpisodeSpec& spec);

/// The spec's variation as recorded in the report ({floor, lighting, light_direction,
/// distractors: [{name, kind, colour, size_m, position_m}]}).
nlohmann::json variation_json(const EpisodeSpec& spec);

}  // namespace pawprint::sim
