// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/eval/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "pawprint/core/clock.hpp"
#include "pawprint/core/config_node.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/runtime/pipeline.hpp"
#include "pawprint/sim/simulated_backend.hpp"

namespace pawprint::sim {

using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
/// A paw ball's footprint radius (ball radius plus a little slip), kept clear of distractors.
constexpr double kFootRadiusM = 0.015;

// --- Region file ---------------------------------------------------------------------------

void read_interval(const ConfigNode& n, double lo_limit, double hi_limit, double scale,
                   Interval& out) {
  if (!n.present()) return;
  const auto v = n.as_numbers(2);
  if (!v) return;
  const double lo = (*v)[0], hi = (*v)[1];
  if (!(lo >= lo_limit && hi <= hi_limit && lo <= hi)) {
    std::ostringstream msg;
    msg << "must be [lo, hi] with " << lo_limit << " <= lo <= hi <= " << hi_limit;
    n.error(msg.str());
    return;
  }
  out = {lo * scale, hi * scale};
}

void read_band(const ConfigNode& n, Interval& x, Interval& abs_y,
               const std::vector<std::string>& extra_keys = {}) {
  if (!n.expect_map()) return;
  std::vector<std::string> keys{"x_m", "abs_y_m"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  n.check_keys(keys);
  if (n.require("x_m")) read_interval(n["x_m"], -2.0, 2.0, 1.0, x);
  if (n.require("abs_y_m")) read_interval(n["abs_y_m"], 0.0, 2.0, 1.0, abs_y);
}

/// `reachable:` — a band {x_m, abs_y_m} or a zone reference {zone: {posture, cell_mm,
/// mark_size_m}}.
void read_reachable(const ConfigNode& n, SamplingRegion& r) {
  if (!n.expect_map()) return;
  if (!n["zone"].present()) {
    read_band(n, r.reach_x_m, r.reach_abs_y_m, {"zone"});
    return;
  }
  n.check_keys({"zone"});
  const ConfigNode z = n["zone"];
  if (!z.expect_map()) return;
  z.check_keys({"posture", "cell_mm", "mark_size_m"});
  ZoneReference ref;
  if (z.require("posture")) {
    const ConfigNode p = z["posture"];
    if (auto name = p.as_string()) ref.posture = *name;
    ref.where.file = p.file();
    ref.where.line = p.line();
    ref.where.column = p.column();
    ref.where.key_path = p.path();
  }
  if (z["cell_mm"].present()) {
    if (auto v = z["cell_mm"].as_number()) {
      if (*v >= 0.5 && *v <= 20.0)
        ref.cell_m = *v / 1000.0;
      else
        z["cell_mm"].error("must be a number in [0.5, 20]");
    }
  }
  if (z["mark_size_m"].present()) {
    if (auto v = z["mark_size_m"].as_number()) {
      if (*v > 0.0 && *v <= 0.2)
        ref.mark_size_m = *v;
      else
        z["mark_size_m"].error("must be a number in (0, 0.2]");
    }
  }
  r.zone = ref;
  r.near_miss_share = 0.15;
}

std::optional<SamplingRegion> read_region(const ConfigNode& root) {
  Diagnostics& diagnostics = root.diagnostics();
  const std::size_t errors_before = diagnostics.error_count();
  SamplingRegion r;
  r.source = root.file();
  if (!root.expect_map()) return std::nullopt;
  root.check_keys(
      {"schema_version", "reachable", "near_miss", "out_of_reach", "mark_yaw_deg", "distractors"});
  if (root.require("schema_version")) {
    if (auto v = root["schema_version"].as_int(); v && *v != 1)
      root["schema_version"].error("unsupported schema_version " + std::to_string(*v) +
                                   " (this build reads 1)");
  }
  if (root.require("reachable")) read_reachable(root["reachable"], r);
  const ConfigNode near = root["near_miss"];
  if (near.present() && near.expect_map()) {
    near.check_keys({"share", "within_m"});
    if (!r.zone) near.error("needs `reachable: {zone: ...}` (a near miss is outside the zone)");
    if (near["share"].present()) {
      if (auto v = near["share"].as_number()) {
        if (*v >= 0.0 && *v <= 1.0)
          r.near_miss_share = *v;
        else
          near["share"].error("must be a number in [0, 1]");
      }
    }
    if (near["within_m"].present()) {
      if (auto v = near["within_m"].as_number()) {
        if (*v > 0.0 && *v <= 0.2)
          r.near_miss_within_m = *v;
        else
          near["within_m"].error("must be a number in (0, 0.2]");
      }
    }
  }
  if (root.require("out_of_reach")) read_band(root["out_of_reach"], r.far_x_m, r.far_abs_y_m);
  read_interval(root["mark_yaw_deg"], -360.0, 360.0, kPi / 180.0, r.mark_yaw_rad);
  const ConfigNode d = root["distractors"];
  if (d.present()) {
    read_band(d, r.distractor_x_m, r.distractor_abs_y_m, {"clearance_m"});
    if (d.is_map() && d["clearance_m"].present()) {
      if (auto v = d["clearance_m"].as_number()) {
        if (*v >= 0.0 && *v <= 0.5)
          r.distractor_clearance_m = *v;
        else
          d["clearance_m"].error("must be a number in [0, 0.5]");
      }
    }
  }
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return r;
}

// --- Variations ----------------------------------------------------------------------------

Floor make_floor(FloorKind kind, Rgb c1, Rgb c2, double tile_m) {
  Floor f;
  f.kind = kind;
  for (int i = 0; i < 3; ++i) {
    f.colour[i] = c1[i] / 255.0;
    f.colour2[i] = c2[i] / 255.0;
  }
  f.tile_m = tile_m;
  return f;
}

struct DistractorTemplate {
  const char* name;
  DistractorKind kind;
  Rgb colour;  // 0..255
  Interval size_m;
};
// The colours a red-mark detector can confuse: a bright light-coloured blob (glare), orange and
// pink objects (the colours of configs/worlds/green_carpet_disc.yaml).
const DistractorTemplate kDistractors[] = {
    {"glare", DistractorKind::blob, {255, 250, 235}, {0.05, 0.09}},
    {"orange_ball", DistractorKind::ball, {255, 130, 0}, {0.035, 0.05}},
    {"pink_box", DistractorKind::box, {255, 120, 180}, {0.03, 0.045}},
};
// Things of the mark's own colour (the world's mark is (217, 26, 26)) and a red-orange that the
// detectors' colour tests accept: 3-D objects (balls, boxes, open cups), flat red patches of a
// size no 40 mm mark has on the floor (the mark model's 25 % tolerance, and a margin), and
// red-orange patches of the mark's size (hue 16°, outside the red class's 0° ± 10°). A flat red
// patch of the mark's size and shape is a second mark, not a distractor.
const DistractorTemplate kRedThings[] = {
    {"red_ball", DistractorKind::ball, {217, 26, 26}, {0.03, 0.05}},
    {"red_orange_ball", DistractorKind::ball, {255, 77, 13}, {0.03, 0.05}},
    {"red_box", DistractorKind::box, {217, 26, 26}, {0.03, 0.045}},
    {"red_orange_box", DistractorKind::box, {255, 77, 13}, {0.03, 0.045}},
    {"red_cup", DistractorKind::cup, {217, 26, 26}, {0.035, 0.06}},
    {"red_orange_cup", DistractorKind::cup, {255, 77, 13}, {0.035, 0.06}},
    {"small_red_patch", DistractorKind::patch, {217, 26, 26}, {0.012, 0.024}},
    {"large_red_patch", DistractorKind::patch, {217, 26, 26}, {0.065, 0.09}},
    // The mark's size and shape in red-orange: only the mark model's colour class rejects it.
    {"red_orange_square", DistractorKind::square_patch, {255, 77, 13}, {0.035, 0.045}},
};

}  // namespace

std::optional<SamplingRegion> load_sampling_region(const std::filesystem::path& file,
                                                   Diagnostics& diagnostics) {
  const auto root = load_yaml_file(file, diagnostics);
  if (!root) return std::nullopt;
  return read_region(*root);
}

std::optional<SamplingRegion> load_sampling_region_text(const std::string& text,
                                                        const std::string& file_label,
                                                        Diagnostics& diagnostics) {
  const auto root = load_yaml_text(text, file_label, diagnostics);
  if (!root) return std::nullopt;
  return read_region(*root);
}

std::filesystem::path default_sampling_region_path() {
  namespace fs = std::filesystem;
  const fs::path relative = fs::path("configs") / "eval" / "reach_mark.yaml";
  if (const char* env = std::getenv("PAWPRINT_SOURCE_DIR"); env != nullptr && *env != '\0')
    return fs::path(env) / relative;
  std::error_code ec;
  for (fs::path dir = fs::read_symlink("/proc/self/exe", ec).parent_path(); !ec && !dir.empty();
       dir = dir.parent_path()) {
    if (fs::exists(dir / relative, ec)) return dir / relative;
    if (dir == dir.parent_path()) break;
  }
  return relative;  // relative to the working directory
}

std::string WorldVariations::to_string() const {
  std::vector<std::string> parts;
  if (floor) parts.emplace_back("floor");
  if (lighting) parts.emplace_back("lighting");
  if (distractors) parts.emplace_back("distractors");
  if (red_things) parts.emplace_back("red_things");
  if (second_marks) parts.emplace_back("second_marks");
  return parts.empty() ? "none" : join(parts, ",");
}

WorldVariations parse_world_variations(const std::string& list) {
  WorldVariations v;
  std::stringstream in(list);
  std::string word;
  while (std::getline(in, word, ',')) {
    if (word == "floor")
      v.floor = true;
    else if (word == "lighting")
      v.lighting = true;
    else if (word == "distractors")
      v.distractors = true;
    else if (word == "red_things")
      v.red_things = true;
    else if (word == "second_marks")
      v.second_marks = true;
    else if (word == "all")
      v.floor = v.lighting = v.distractors = v.red_things = v.second_marks = true;
    else if (word != "none" && !word.empty())
      throw std::invalid_argument(
          "--world-variations: '" + word +
          "' is not one of floor, lighting, distractors, red_things, second_marks, all, none");
  }
  return v;
}

const std::vector<std::pair<std::string, Floor>>& variation_floors() {
  // The floors of configs/worlds/*.yaml.
  static const std::vector<std::pair<std::string, Floor>> floors{
      {"grey", make_floor(FloorKind::plain, {128, 128, 128}, {128, 128, 128}, 0.1)},
      {"green_carpet", make_floor(FloorKind::carpet, {40, 110, 45}, {25, 80, 30}, 0.004)},
      {"wood", make_floor(FloorKind::wood, {170, 120, 70}, {150, 100, 55}, 0.05)},
      {"checker", make_floor(FloorKind::checker, {150, 150, 150}, {90, 90, 90}, 0.1)},
  };
  return floors;
}

const std::vector<std::pair<std::string, Lighting>>& variation_lightings() {
  // The world files' presets (world.cpp, lighting.preset); the direction is drawn per episode.
  static const std::vector<std::pair<std::string, Lighting>> lightings{
      {"dim", Lighting{{0.3, 0.2, -1.0}, 0.35, 0.12}},
      {"bright", Lighting{{0.3, 0.2, -1.0}, 0.9, 0.35}},
  };
  return lightings;
}

// --- Zone --------------------------------------------------------------------------------------

std::string mark_kind_name(MarkKind kind) {
  switch (kind) {
    case MarkKind::zone:
      return "zone";
    case MarkKind::near_miss:
      return "near_miss";
    case MarkKind::far:
      return "far";
  }
  return "zone";
}

std::uint8_t zone_cell_at(const skills::PawZone& paw, const Eigen::Vector2d& floor_m) {
  if (paw.cell_m <= 0.0) return 0;
  // Cell (ix, iy) covers centre ± cell/2: [centre − cell/2, centre + cell/2).
  const Eigen::Vector2d k = (floor_m - paw.origin_m) / paw.cell_m;
  const double fx = std::floor(k.x() + 0.5), fy = std::floor(k.y() + 0.5);
  if (fx < 0 || fy < 0 || fx >= paw.nx || fy >= paw.ny) return 0;
  const auto i = static_cast<std::size_t>(fy) * static_cast<std::size_t>(paw.nx) +
                 static_cast<std::size_t>(fx);
  return i < paw.cells.size() ? paw.cells[i] : 0;
}

bool SamplingZone::usable(const Eigen::Vector2d& floor_m) const {
  for (const skills::PawZone& p : zone.paws)
    if ((zone_cell_at(p, floor_m) & skills::kUsable) == skills::kUsable) return true;
  return false;
}

double SamplingZone::distance_to_usable_m(const Eigen::Vector2d& floor_m) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < paws.size(); ++k) {
    const double half = 0.5 * zone.paws[k].cell_m;
    for (const Eigen::Vector2d& c : paws[k].usable) {
      const Eigen::Vector2d d = ((floor_m - c).cwiseAbs().array() - half).cwiseMax(0.0).matrix();
      best = std::min(best, d.norm());
    }
  }
  return best;
}

std::string SamplingZone::quarter(std::size_t paw, const Eigen::Vector2d& floor_m) const {
  const Paw& p = paws.at(paw);
  return std::string(floor_m.x() >= p.median_x_m ? "front" : "back") +
         (std::abs(floor_m.y()) >= p.median_abs_y_m ? "_outer" : "_inner");
}

namespace {
double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

SamplingZone prepare_sampling_zone(skills::ReachZone zone, const Eigen::Vector2d& world_offset_m,
                                   double near_miss_within_m) {
  SamplingZone s;
  s.zone = std::move(zone);
  s.world_offset_m = world_offset_m;
  s.near_miss_within_m = near_miss_within_m;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  double cell = 0.0;
  for (std::size_t k = 0; k < 2; ++k) {
    const skills::PawZone& pz = s.zone.paws[k];
    std::vector<double> xs, ys;
    for (int iy = 0; iy < pz.ny; ++iy) {
      for (int ix = 0; ix < pz.nx; ++ix) {
        const std::size_t i = static_cast<std::size_t>(iy) * static_cast<std::size_t>(pz.nx) +
                              static_cast<std::size_t>(ix);
        if (i >= pz.cells.size() || (pz.cells[i] & skills::kUsable) != skills::kUsable) continue;
        const Eigen::Vector2d c = pz.origin_m + pz.cell_m * Eigen::Vector2d(ix, iy);
        s.paws[k].usable.push_back(c);
        xs.push_back(c.x());
        ys.push_back(std::abs(c.y()));
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
        cell = std::max(cell, pz.cell_m);
      }
    }
    s.paws[k].median_x_m = median_of(xs);
    s.paws[k].median_abs_y_m = median_of(ys);
  }
  if (s.paws[0].usable.empty() && s.paws[1].usable.empty())
    throw std::invalid_argument("the reach zone of posture '" + s.zone.posture +
                                "' is empty: no cell is usable (reachable and seen whole) by "
                                "either front paw");
  // Candidate cells of the near-miss band: a grid over the usable cells' box widened by the
  // band; a cell whose centre is farther than band + one cell from every usable cell holds no
  // point of the band.
  s.near_cell_m = cell;
  const double reach = near_miss_within_m + cell;
  lo.array() -= reach;
  hi.array() += reach;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell));
  for (int iy = 0; iy <= ny; ++iy) {
    for (int ix = 0; ix <= nx; ++ix) {
      const Eigen::Vector2d c = lo + cell * Eigen::Vector2d(ix, iy);
      const double d = s.distance_to_usable_m(c);
      if (d <= reach) s.near_cells.push_back(c);
    }
  }
  return s;
}

Eigen::Vector2d zone_world_offset(const skills::ReachZone& zone,
                                  const std::vector<Eigen::Vector2d>& start_feet_m) {
  if (start_feet_m.size() < 2)
    throw std::invalid_argument("zone_world_offset: needs the front paws' start positions");
  const Eigen::Vector2d world = 0.5 * (start_feet_m[0] + start_feet_m[1]);
  const Eigen::Vector2d floor = 0.5 * (zone.paws[0].contact_m + zone.paws[1].contact_m);
  return world - floor;
}

namespace {

/// The rigid motion (yaw about the zone's mid-paw point, then offset) that takes the zone's two
/// front contacts onto front paws standing at `front_paws_world_m`.
struct StanceMotion {
  double yaw_rad = 0.0;
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d zone_mid_m = Eigen::Vector2d::Zero();
};
StanceMotion stance_motion(const SamplingZone& zone,
                           const std::array<Eigen::Vector2d, 2>& front_paws_world_m) {
  StanceMotion m;
  const Eigen::Vector2d zone_lf_rf = zone.zone.paws[0].contact_m - zone.zone.paws[1].contact_m;
  const Eigen::Vector2d world_lf_rf = front_paws_world_m[0] - front_paws_world_m[1];
  m.yaw_rad =
      std::atan2(world_lf_rf.y(), world_lf_rf.x()) - std::atan2(zone_lf_rf.y(), zone_lf_rf.x());
  m.yaw_rad = std::atan2(std::sin(m.yaw_rad), std::cos(m.yaw_rad));
  m.offset_m = zone_world_offset(zone.zone, {front_paws_world_m[0], front_paws_world_m[1]});
  m.zone_mid_m = 0.5 * (zone.zone.paws[0].contact_m + zone.zone.paws[1].contact_m);
  return m;
}

}  // namespace

std::pair<Eigen::Vector2d, double> lay_in_stance(
    const Eigen::Vector2d& drawn_m, double yaw_rad, const SamplingZone& zone,
    const std::array<Eigen::Vector2d, 2>& front_paws_world_m) {
  const StanceMotion m = stance_motion(zone, front_paws_world_m);
  const Eigen::Vector2d floor = drawn_m - zone.world_offset_m;  // drawn, zone coordinates
  const Eigen::Vector2d world =
      m.zone_mid_m + m.offset_m + Eigen::Rotation2Dd(m.yaw_rad) * (floor - m.zone_mid_m);
  return {world, yaw_rad + m.yaw_rad};
}

std::pair<Eigen::Vector2d, double> lay_in_stance(
    const EpisodeSpec& spec, const SamplingZone& zone,
    const std::array<Eigen::Vector2d, 2>& front_paws_world_m) {
  return lay_in_stance(spec.mark_m, spec.mark_yaw_rad, zone, front_paws_world_m);
}

StanceJudgement judge_in_stance(const EpisodeSpec& spec, const SamplingZone& zone,
                                const std::array<Eigen::Vector2d, 2>& front_paws_world_m) {
  StanceJudgement j;
  j.spec = spec;
  j.drawn_as = spec.kind;
  // The rigid motion that takes the zone's two front contacts onto where the paws stood: a
  // robot turned by something it met is judged in its turned stance.
  const StanceMotion m = stance_motion(zone, front_paws_world_m);
  j.yaw_rad = m.yaw_rad;
  j.offset_m = m.offset_m;
  const Eigen::Vector2d zone_mid = m.zone_mid_m;
  // Turned back about the paws' midpoint (the zone's midpoint + the offset).
  const Eigen::Vector2d p =
      zone_mid + Eigen::Rotation2Dd(-j.yaw_rad) * (spec.mark_m - j.offset_m - zone_mid);
  j.floor_m = p;
  j.zone_distance_m = zone.distance_to_usable_m(p);
  if (spec.kind == MarkKind::far) return j;
  EpisodeSpec& s = j.spec;
  s.quarter.clear();
  s.reachable = false;
  s.kind = MarkKind::near_miss;
  for (std::size_t paw = 0; paw < 2; ++paw) {  // LF first, as the sampling
    if ((zone_cell_at(zone.zone.paws[paw], p) & skills::kUsable) == skills::kUsable) {
      s.kind = MarkKind::zone;
      s.reachable = true;
      s.quarter = zone.quarter(paw, p);
      j.zone_distance_m = 0.0;
      break;
    }
  }
  return j;
}

EpisodeSpec sample_episode(std::uint64_t seed, int index, const SamplingRegion& region,
                           double unreachable_share, const WorldVariations& variations,
                           const std::vector<Eigen::Vector2d>& feet_m, double mark_size_m,
                           const SamplingZone* zone) {
  if (region.zone && zone == nullptr)
    throw std::invalid_argument(
        "sample_episode: the region draws reachable marks from a zone; pass its computed zone");
  EpisodeSpec s;
  s.index = index;
  s.sim_seed = seed + static_cast<std::uint64_t>(index);
  {
    // The mark stream (the same draws as the first pawprint eval, so old seeds reproduce).
    std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(index));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double kind = u(rng);
    const double near_share = region.zone ? region.near_miss_share : 0.0;
    s.kind = kind < unreachable_share                ? MarkKind::far
             : kind < unreachable_share + near_share ? MarkKind::near_miss
                                                     : MarkKind::zone;
    s.reachable = s.kind == MarkKind::zone;
    const double side = u(rng) < 0.5 ? 1.0 : -1.0;
    if (s.kind == MarkKind::far) {
      s.mark_m.x() = region.far_x_m.draw(u(rng));
      s.mark_m.y() = side * region.far_abs_y_m.draw(u(rng));
    } else if (!region.zone) {
      s.mark_m.x() = region.reach_x_m.draw(u(rng));
      s.mark_m.y() = side * region.reach_abs_y_m.draw(u(rng));
    } else {
      const auto pick_index = [&](std::size_t n) {
        return std::min(n - 1, static_cast<std::size_t>(u(rng) * static_cast<double>(n)));
      };
      const std::size_t n_lf = zone->paws[0].usable.size();
      const std::size_t n_rf = zone->paws[1].usable.size();
      bool found = false;
      for (int attempt = 0; attempt < 1000 && !found; ++attempt) {
        if (s.kind == MarkKind::zone) {
          // Uniform over the union of both paws' usable cells: a cell of either, a point in
          // it; a point of RF's cell that LF's zone covers too is drawn again (no double weight).
          const std::size_t k = pick_index(n_lf + n_rf);
          const std::size_t paw = k < n_lf ? 0 : 1;
          const Eigen::Vector2d& c = zone->paws[paw].usable[paw == 0 ? k : k - n_lf];
          const double cell = zone->zone.paws[paw].cell_m;
          const Eigen::Vector2d p = c + cell * Eigen::Vector2d(u(rng) - 0.5, u(rng) - 0.5);
          if ((zone_cell_at(zone->zone.paws[paw], p) & skills::kUsable) != skills::kUsable)
            continue;  // on the cell's far edge (half-open cells)
          if (paw == 1 &&
              (zone_cell_at(zone->zone.paws[0], p) & skills::kUsable) == skills::kUsable)
            continue;
          s.mark_m = p + zone->world_offset_m;
          s.quarter = zone->quarter(paw, p);
          found = true;
        } else {
          // Uniform over the band: a candidate cell, a point in it, kept if no paw's zone covers
          // it and it is within the band of a usable cell.
          const Eigen::Vector2d& c = zone->near_cells[pick_index(zone->near_cells.size())];
          const Eigen::Vector2d p =
              c + zone->near_cell_m * Eigen::Vector2d(u(rng) - 0.5, u(rng) - 0.5);
          if (zone->usable(p) || zone->distance_to_usable_m(p) > zone->near_miss_within_m) continue;
          s.mark_m = p + zone->world_offset_m;
          found = true;
        }
      }
      if (!found)
        throw std::runtime_error("sample_episode: no " + mark_kind_name(s.kind) +
                                 " point found in 1000 draws (episode " + std::to_string(index) +
                                 ")");
    }
    s.mark_yaw_rad = region.mark_yaw_rad.draw(u(rng));
  }
  // The variation stream: always drawn in full, so each part is the same whichever are on.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), 0x7a1d5u};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto pick = [&](std::size_t n) {
    return std::min(n - 1, static_cast<std::size_t>(u(rng) * static_cast<double>(n)));
  };
  const std::size_t floor = pick(variation_floors().size());
  const std::size_t lighting = pick(variation_lightings().size());
  const double azimuth = u(rng) * 2.0 * kPi;
  const double tilt = u(rng) * 40.0 * kPi / 180.0;  // from the vertical
  if (variations.floor) s.floor = variation_floors()[floor].first;
  if (variations.lighting) {
    s.lighting = variation_lightings()[lighting].first;
    s.light_direction_m = {std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                           -std::cos(tilt)};
  }
  // Distractors, then the red things (drawn after, so that switching them on leaves the rest of
  // the episode as it was). Rejection sampling: clear of the mark (its half diagonal) and of every
  // foot; a red thing also clear of the things placed before it.
  std::vector<std::pair<Eigen::Vector2d, double>> placed;  // centre, radius
  const auto place = [&](const DistractorTemplate& t, std::size_t k, bool on, bool apart) {
    const double size = t.size_m.draw(u(rng));
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double side = u(rng) < 0.5 ? 1.0 : -1.0;
      const Eigen::Vector2d p(region.distractor_x_m.draw(u(rng)),
                              side * region.distractor_abs_y_m.draw(u(rng)));
      const double radius = distractor_radius_m(t.kind, size);
      const double gap = radius + region.distractor_clearance_m;
      bool clear = (p - s.mark_m).norm() > gap + mark_size_m * std::sqrt(0.5);
      for (const Eigen::Vector2d& foot : feet_m)
        clear = clear && (p - foot).norm() > gap + kFootRadiusM;
      if (apart)
        for (const auto& [q, radius] : placed) clear = clear && (p - q).norm() > gap + radius;
      if (!clear) continue;
      if (on) {
        Distractor d;
        d.name = std::string(apart ? kRedThingPrefix : "eval_") + t.name + "_" + std::to_string(k);
        d.kind = t.kind;
        for (int i = 0; i < 3; ++i) d.colour[i] = t.colour[i] / 255.0;
        d.size_m = size;
        d.position_m = p;
        s.distractors.push_back(d);
        placed.emplace_back(p, radius);
      }
      return;
    }
  };
  const std::size_t count = 1 + pick(3);
  for (std::size_t k = 0; k < count; ++k)
    place(kDistractors[pick(std::size(kDistractors))], k, variations.distractors, false);
  const std::size_t red_count = 1 + pick(2);
  for (std::size_t k = 0; k < red_count; ++k)
    place(kRedThings[pick(std::size(kRedThings))], count + k, variations.red_things, true);
  // A second mark (drawn last, so the rest stays as it was), its centre at least 0.1 m from the
  // mark's (the search merges detections within 30 mm into one candidate) and clear of the red
  // things. Beside a zone mark, half of them are reachable too (either may be touched): uniform
  // over both paws' usable cells, every point kSecondMarkInsideM around it usable (a margin: the
  // eval lays it by the standing robot, but judges only the first mark in that stance). The rest
  // lie out of reach of both paws: where distractors go, beyond a zone's near-miss band (without
  // a zone, in the far band), clear of the feet too.
  const double second_yaw = region.mark_yaw_rad.draw(u(rng));
  const bool second_reachable = u(rng) < 0.5 && zone != nullptr && s.kind == MarkKind::zone;
  const Interval& second_x = zone != nullptr ? region.distractor_x_m : region.far_x_m;
  const Interval& second_y = zone != nullptr ? region.distractor_abs_y_m : region.far_abs_y_m;
  const double radius = mark_size_m * std::sqrt(0.5);
  for (int attempt = 0; attempt < (second_reachable ? 1000 : 100); ++attempt) {
    Eigen::Vector2d p;
    bool clear = true;
    if (second_reachable) {
      const std::size_t k_paw = pick(2);
      const SamplingZone::Paw& paw = zone->paws[k_paw];
      if (paw.usable.empty()) continue;
      const double cell = zone->zone.paws[k_paw].cell_m;
      const Eigen::Vector2d floor_m =
          paw.usable[pick(paw.usable.size())] + cell * Eigen::Vector2d(u(rng) - 0.5, u(rng) - 0.5);
      for (int k = 0; k < 16; ++k) {
        const double a = k * kPi / 8.0;
        clear = clear && zone->usable(floor_m + kSecondMarkInsideM *
                                                    Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      p = floor_m + zone->world_offset_m;
    } else {
      const double side = u(rng) < 0.5 ? 1.0 : -1.0;
      p = Eigen::Vector2d(second_x.draw(u(rng)), side * second_y.draw(u(rng)));
      for (const Eigen::Vector2d& foot : feet_m)
        clear = clear && (p - foot).norm() > radius + region.distractor_clearance_m + kFootRadiusM;
      if (zone != nullptr) {
        const Eigen::Vector2d floor_m = p - zone->world_offset_m;
        clear = clear && !zone->usable(floor_m) &&
                zone->distance_to_usable_m(floor_m) > zone->near_miss_within_m + radius;
      }
    }
    // Centres 0.1 m apart, and an out-of-reach one its half diagonal more.
    clear = clear && (p - s.mark_m).norm() > 0.1 + (second_reachable ? 0.0 : radius);
    for (const auto& [q, r] : placed)
      clear = clear && (p - q).norm() > radius + region.distractor_clearance_m + r;
    if (!clear) continue;
    if (variations.second_marks)
      s.second_marks.push_back({p, second_yaw, mark_size_m, second_reachable});
    break;
  }
  return s;
}

bool in_shard(int index, int shard, int shards) { return index % shards == shard; }

World world_variant(const World& base, const EpisodeSpec& spec) {
  World w = base;
  for (const auto& [name, floor] : variation_floors())
    if (name == spec.floor) w.floor = floor;
  for (const auto& [name, lighting] : variation_lightings()) {
    if (name == spec.lighting) {
      w.lighting = lighting;
      w.lighting.direction = spec.light_direction_m;
    }
  }
  w.distractors.insert(w.distractors.end(), spec.distractors.begin(), spec.distractors.end());
  for (std::size_t k = 0; k < spec.second_marks.size() && !base.marks.empty(); ++k) {
    Mark m = base.marks.front();
    m.name = kSecondMarkPrefix + std::to_string(k);
    m.position_m = spec.second_marks[k].position_m;
    m.yaw_rad = spec.second_marks[k].yaw_rad;
    m.path.reset();
    w.marks.push_back(m);
  }
  if (!spec.floor.empty() || !spec.lighting.empty() || !spec.distractors.empty() ||
      !spec.second_marks.empty())
    w.name = base.name + "+variant" + std::to_string(spec.index);
  return w;
}

json variation_json(const EpisodeSpec& spec) {
  json v;
  v["floor"] = spec.floor.empty() ? json() : json(spec.floor);
  v["lighting"] = spec.lighting.empty() ? json() : json(spec.lighting);
  v["light_direction"] = spec.lighting.empty()
                             ? json()
                             : json{spec.light_direction_m.x(), spec.light_direction_m.y(),
                                    spec.light_direction_m.z()};
  v["distractors"] = json::array();
  for (const Distractor& d : spec.distractors) {
    v["distractors"].push_back(
        {{"name", d.name},
         {"kind", distractor_kind_name(d.kind)},
         {"colour", {d.colour[0] * 255, d.colour[1] * 255, d.colour[2] * 255}},
         {"size_m", d.size_m},
         {"position_m", {d.position_m.x(), d.position_m.y()}}});
  }
  v["second_marks"] = json::array();
  for (std::size_t k = 0; k < spec.second_marks.size(); ++k) {
    const EpisodeSpec::SecondMark& m = spec.second_marks[k];
    v["second_marks"].push_back({{"name", kSecondMarkPrefix + std::to_string(k)},
                                 {"reachable", m.reachable},
                                 {"position_m", {m.position_m.x(), m.position_m.y()}},
                                 {"yaw_rad", m.yaw_rad},
                                 {"size_m", m.size_m}});
  }
  return v;
}

StartGeometry start_geometry(const std::filesystem::path& config) {
  SimClock clock;
  auto pipeline = load_pipeline(config, clock);
  Simulator* s = simulator_of(*pipeline);
  if (s == nullptr)
    throw std::invalid_argument(config.string() + ": eval needs backend: { plugin: mujoco_sim }");
  if (s->world().marks.empty())
    throw std::invalid_argument(config.string() + ": the simulator world has no mark");
  StartGeometry g;
  for (const PawTruth& paw : s->paw_truth()) g.feet_m.push_back(paw.ball_centre_m.head<2>());
  g.mark_size_m = s->world().marks.front().size_m;
  return g;
}

SamplingZone sampling_zone_for(const std::filesystem::path& config, const SamplingRegion& region,
                               const StartGeometry& start) {
  if (!region.zone)
    throw std::invalid_argument(region.source.string() + ": the region has no zone reference");
  const ZoneReference& ref = *region.zone;
  SimClock clock;
  auto pipeline = load_pipeline(config, clock);
  const auto robot = pipeline->robot();
  if (!robot)
    throw std::invalid_argument(config.string() +
                                ": the zone needs the config's robot description");
  const auto& postures = robot->description().postures;
  if (postures.find(ref.posture) == postures.end()) {
    std::vector<std::string> names;
    for (const auto& [name, joints] : postures) names.push_back(name);
    Diagnostics d;
    Diagnostic e = ref.where;
    e.message = "'" + ref.posture + "' is not a posture of the robot description of " +
                config.string() + "; it has " + join(names);
    const std::string guess = closest_match(ref.posture, names);
    if (!guess.empty()) e.message += " (did you mean '" + guess + "'?)";
    d.add(e);
    throw ConfigError(d);
  }
  skills::ReachZoneOptions options;
  options.cell_m = ref.cell_m;
  options.mark_size_m = ref.mark_size_m > 0.0 ? ref.mark_size_m : start.mark_size_m;
  options.head_poses = skills::mapper_head_poses(*pipeline);  // lookup tables: their poses only
  skills::ReachZone zone = skills::compute_reach_zone(*robot, robot->posture(ref.posture),
                                                      skills::solvers_of(*pipeline), options);
  zone.posture = ref.posture;
  const Eigen::Vector2d offset = zone_world_offset(zone, start.feet_m);
  return prepare_sampling_zone(std::move(zone), offset, region.near_miss_within_m);
}

}  // namespace pawprint::sim
