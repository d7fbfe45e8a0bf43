// SPDX-License-Identifier: Apache-2.0
#include "pawprint/lookup_table/table.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Eigenvalues>

namespace pawprint::lookup_table {
namespace {

constexpr const char* kMagic = "pawprint_lut";
constexpr const char* kEndHeader = "end_header";

bool little_endian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// A 3×3 homography from normalised pixel to normalised floor coordinates by the direct linear
// transform: the eigenvector of the smallest eigenvalue of the accumulated normal matrix.
struct HomographyFit {
  Eigen::Matrix<double, 9, 9> ata = Eigen::Matrix<double, 9, 9>::Zero();
  void add(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double weight) {
    Eigen::Matrix<double, 9, 1> r1, r2;
    r1 << p.x(), p.y(), 1, 0, 0, 0, -q.x() * p.x(), -q.x() * p.y(), -q.x();
    r2 << 0, 0, 0, p.x(), p.y(), 1, -q.y() * p.x(), -q.y() * p.y(), -q.y();
    ata.selfadjointView<Eigen::Lower>().rankUpdate(r1, weight);
    ata.selfadjointView<Eigen::Lower>().rankUpdate(r2, weight);
  }
  Eigen::Matrix3d solve() const {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> es(
        ata.selfadjointView<Eigen::Lower>());
    const Eigen::Matrix<double, 9, 1> h = es.eigenvectors().col(0);
    Eigen::Matrix3d m;
    m << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
    return m;
  }
};

}  // namespace

LookupTable::LookupTable(TableHeader header) : header_(std::move(header)) {
  if (header_.width_px < 2 || header_.height_px < 2) {
    throw std::invalid_argument("a lookup table needs at least 2x2 cells");
  }
  cells_.resize(2 * static_cast<std::size_t>(header_.width_px) * header_.height_px);
  for (std::size_t k = 0; k < cells_.size(); k += 2) {
    cells_[k] = std::nanf("");
    cells_[k + 1] = static_cast<float>(CellReason::not_sampled);
  }
}

int LookupTable::valid_cells() const {
  int n = 0;
  for (std::size_t k = 0; k < cells_.size(); k += 2) n += std::isnan(cells_[k]) ? 0 : 1;
  return n;
}

MappingStatus LookupTable::none_status(double u, double v) const {
  const int i = static_cast<int>(std::lround(u)), j = static_cast<int>(std::lround(v));
  const float* c = cell(i, j);
  if (!std::isnan(c[0])) return MappingStatus::out_of_range;  // at the rim of the valid region
  return static_cast<int>(c[1]) == static_cast<int>(CellReason::above_horizon)
             ? MappingStatus::above_horizon
             : MappingStatus::out_of_range;
}

void LookupTable::write(const std::filesystem::path& file) const {
  if (!little_endian()) throw std::runtime_error("lookup tables are written little-endian only");
  YAML::Emitter e;
  const TableHeader& h = header_;
  e << YAML::BeginMap;
  e << YAML::Key << kMagic << YAML::Value << kFormatVersion;
  e << YAML::Key << "width_px" << YAML::Value << h.width_px;
  e << YAML::Key << "height_px" << YAML::Value << h.height_px;
  e << YAML::Key << "head_rad" << YAML::Value << YAML::Flow
    << std::vector<double>{h.head.tilt_rad, h.head.pan_rad, h.head.nod_rad};
  e << YAML::Key << "floor_normal" << YAML::Value << YAML::Flow
    << std::vector<double>{h.floor.normal.x(), h.floor.normal.y(), h.floor.normal.z()};
  e << YAML::Key << "floor_offset_m" << YAML::Value << h.floor.offset_m;
  e << YAML::Key << "body_height_m" << YAML::Value << h.body_height_m;
  e << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "fx_px" << YAML::Value << h.fx_px << YAML::Key << "fy_px" << YAML::Value
    << h.fy_px << YAML::Key << "cx_px" << YAML::Value << h.cx_px << YAML::Key << "cy_px"
    << YAML::Value << h.cy_px;
  e << YAML::EndMap;
  e << YAML::Key << "robot" << YAML::Value << h.robot;
  e << YAML::Key << "world" << YAML::Value << h.world;
  e << YAML::Key << "built_by" << YAML::Value << h.built_by;
  e << YAML::Key << "samples" << YAML::Value << h.samples;
  e << YAML::Key << "body" << YAML::Value
    << "float32 little-endian x, y per cell, row-major; x NaN: none, y = 0 above horizon, 1 not "
       "sampled";
  e << YAML::EndMap;
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out << e.c_str() << "\n" << kEndHeader << "\n";
  out.write(reinterpret_cast<const char*>(cells_.data()),
            static_cast<std::streamsize>(cells_.size() * sizeof(float)));
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

LookupTable LookupTable::read(const std::filesystem::path& file) {
  if (!little_endian()) throw std::runtime_error("lookup tables are read little-endian only");
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(name + ": cannot open the lookup table");
  std::string text, line;
  bool ended = false;
  while (std::getline(in, line)) {
    if (line == kEndHeader) {
      ended = true;
      break;
    }
    text += line + "\n";
    if (text.size() > 65536) break;
  }
  if (!ended) {
    throw std::runtime_error(name + ": not a lookup table (no `" + std::string(kEndHeader) +
                             "` line after a text header)");
  }
  YAML::Node y;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(name + ": header: " + e.what());
  }
  auto need = [&](const char* key) {
    if (!y[key]) throw std::runtime_error(name + ": header has no `" + key + "`");
    return y[key];
  };
  TableHeader h;
  try {
    const int version = need(kMagic).as<int>();
    if (version != kFormatVersion) {
      throw std::runtime_error(
          fmt::format("{}: format version {}, this build reads {}", name, version, kFormatVersion));
    }
    h.width_px = need("width_px").as<int>();
    h.height_px = need("height_px").as<int>();
    const auto head = need("head_rad").as<std::vector<double>>();
    const auto normal = need("floor_normal").as<std::vector<double>>();
    if (head.size() != 3 || normal.size() != 3) {
      throw std::runtime_error(name + ": head_rad and floor_normal need 3 numbers");
    }
    h.head = {head[0], head[1], head[2]};
    h.floor.normal = Eigen::Vector3d(normal[0], normal[1], normal[2]);
    h.floor.offset_m = need("floor_offset_m").as<double>();
    h.body_height_m = need("body_height_m").as<double>();
    const YAML::Node cam = need("camera");
    h.fx_px = cam["fx_px"].as<double>(0.0);
    h.fy_px = cam["fy_px"].as<double>(0.0);
    h.cx_px = cam["cx_px"].as<double>(0.0);
    h.cy_px = cam["cy_px"].as<double>(0.0);
    h.robot = y["robot"].as<std::string>("");
    h.world = y["world"].as<std::string>("");
    h.built_by = y["built_by"].as<std::string>("");
    h.samples = y["samples"].as<int>(0);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(name + ": header: " + e.what());
  }
  if (h.width_px < 2 || h.height_px < 2 || h.width_px > 10000 || h.height_px > 10000) {
    throw std::runtime_error(
        fmt::format("{}: header size {}x{} is not a camera image", name, h.width_px, h.height_px));
  }
  LookupTable t(h);
  const auto bytes = static_cast<std::streamsize>(t.cells_.size() * sizeof(float));
  in.read(reinterpret_cast<char*>(t.cells_.data()), bytes);
  if (in.gcount() != bytes || in.peek() != std::char_traits<char>::eof()) {
    throw std::runtime_error(fmt::format("{}: body is not {}x{}x2 float32 ({} bytes)", name,
                                         h.width_px, h.height_px, bytes));
  }
  return t;
}

void fill_from_samples(LookupTable& table, const std::vector<Sample>& samples,
                       const FillOptions& options) {
  if (samples.size() < 4) {
    throw std::invalid_argument("filling a lookup table needs at least 4 samples, got " +
                                std::to_string(samples.size()));
  }
  const int w = table.width(), h = table.height();
  // Floor coordinates are normalised around their mean so the DLT is well conditioned.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Sample& s : samples) mean += s.floor_xy_m;
  mean /= static_cast<double>(samples.size());
  double spread = 0.0;
  for (const Sample& s : samples) spread += (s.floor_xy_m - mean).norm();
  spread = std::max(spread / static_cast<double>(samples.size()), 1e-6);
  const Eigen::Vector2d pixel_centre((w - 1) / 2.0, (h - 1) / 2.0);
  const double pixel_scale = std::max(w, h) / 2.0;
  auto pixel_n = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((p - pixel_centre) / pixel_scale);
  };
  auto floor_n = [&](const Eigen::Vector2d& q) { return Eigen::Vector2d((q - mean) / spread); };

  // The horizon: where the global homography's projective denominator changes sign.
  HomographyFit global;
  for (const Sample& s : samples) global.add(pixel_n(s.pixel_px), floor_n(s.floor_xy_m), 1.0);
  const Eigen::Matrix3d hg = global.solve();
  const Eigen::Vector2d p0 = pixel_n(samples.front().pixel_px);
  const double floor_side = hg.row(2).dot(Eigen::Vector3d(p0.x(), p0.y(), 1.0));

  // Buckets of samples, one per radius-sized square, to find the neighbours of a cell quickly.
  const double r = options.radius_px;
  const int bw = static_cast<int>(std::ceil(w / r)) + 1,
            bh = static_cast<int>(std::ceil(h / r)) + 1;
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(bw) * bh);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const int bu = static_cast<int>(std::floor(samples[k].pixel_px.x() / r));
    const int bv = static_cast<int>(std::floor(samples[k].pixel_px.y() / r));
    if (bu < 0 || bv < 0 || bu >= bw || bv >= bh) continue;
    buckets[static_cast<std::size_t>(bv) * bw + bu].push_back(static_cast<int>(k));
  }
  const double sigma2 = (r / 2.0) * (r / 2.0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector2d c(u, v);
      const Eigen::Vector2d cn = pixel_n(c);
      if (floor_side * hg.row(2).dot(Eigen::Vector3d(cn.x(), cn.y(), 1.0)) <= 0.0) {
        table.set_none(u, v, CellReason::above_horizon);
        continue;
      }
      HomographyFit fit;
      int n = 0;
      std::array<bool, 4> quadrant{};
      const int bu = static_cast<int>(u / r), bv = static_cast<int>(v / r);
      for (int j = std::max(0, bv - 1); j <= std::min(bh - 1, bv + 1); ++j) {
        for (int i = std::max(0, bu - 1); i <= std::min(bw - 1, bu + 1); ++i) {
          for (int k : buckets[static_cast<std::size_t>(j) * bw + i]) {
            const Eigen::Vector2d d = samples[k].pixel_px - c;
            const double d2 = d.squaredNorm();
            if (d2 > r * r) continue;
            fit.add(pixel_n(samples[k].pixel_px), floor_n(samples[k].floor_xy_m),
                    std::exp(-d2 / (2.0 * sigma2)));
            quadrant[(d.x() >= 0 ? 1 : 0) + (d.y() >= 0 ? 2 : 0)] = true;
            ++n;
          }
        }
      }
      // At the image's rim there can be no samples beyond it: a quadrant that points out of the
      // image within edge_px is not required (a short extrapolation of an exact homography).
      const bool left = u<options.edge_px, right = u> w - 1 - options.edge_px;
      const bool top = v<options.edge_px, bottom = v> h - 1 - options.edge_px;
      const bool surrounded = (quadrant[0] || left || top) && (quadrant[1] || right || top) &&
                              (quadrant[2] || left || bottom) && (quadrant[3] || right || bottom);
      if (n < options.min_samples || !surrounded) {
        table.set_none(u, v, CellReason::not_sampled);
        continue;
      }
      const Eigen::Vector3d q = fit.solve() * Eigen::Vector3d(cn.x(), cn.y(), 1.0);
      const Eigen::Vector2d xy = mean + spread * q.head<2>() / q.z();
      table.set(u, v, static_cast<float>(xy.x()), static_cast<float>(xy.y()));
    }
  }
}

}  // namespace pawprint::lookup_table
