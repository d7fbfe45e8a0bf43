// SPDX-License-Identifier: Apache-2.0
// The description's link shapes posed by the joints, ray casting against them, and the robot's
// silhouette in the head camera's image.
#include "pawprint/kinematics/body_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace pawprint {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Which chain and link index a joint moves: legs 0..3 with index 0..2; the head is chain 4.
struct LinkRef {
  int chain = -1;  // -1: the trunk
  int index = 0;
};

LinkRef link_ref(const std::optional<JointId>& link) {
  if (!link) return {};
  switch (*link) {
    case JointId::head_tilt:
      return {4, 0};
    case JointId::head_pan:
      return {4, 1};
    case JointId::head_nod:
      return {4, 2};
    default: {
      const std::size_t k = index_of(*link) - index_of(JointId::lf_j1);
      return {static_cast<int>(k / 3), static_cast<int>(k % 3)};
    }
  }
}

Eigen::Vector3d apply(const Eigen::Matrix4d& t, const Eigen::Vector3d& x) {
  return t.topLeftCorner<3, 3>() * x + t.topRightCorner<3, 1>();
}

// Entry distance of the unit ray into a sphere; the origin is outside it.
double ray_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                  double r) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d);
  const double q = oc.squaredNorm() - r * r;
  const double disc = b * b - q;
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : kInf;
}

// Entry distance into the capsule around segment a–b; the origin is outside it. The capsule is
// the union of the finite cylinder and the two end spheres; the ray enters the union where it
// enters the first of them (the cylinder's end discs lie inside the end spheres).
double ray_capsule(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, double r) {
  const Eigen::Vector3d ab = b - a;
  const double length = ab.norm();
  double best = std::min(ray_sphere(o, d, a, r), ray_sphere(o, d, b, r));
  if (length <= 0.0) return best;
  const Eigen::Vector3d m = ab / length;
  const Eigen::Vector3d oa = o - a;
  const Eigen::Vector3d d_perp = d - d.dot(m) * m;
  const Eigen::Vector3d o_perp = oa - oa.dot(m) * m;
  const double qa = d_perp.squaredNorm();
  if (qa > 1e-18) {
    const double qb = o_perp.dot(d_perp);
    const double qc = o_perp.squaredNorm() - r * r;
    const double disc = qb * qb - qa * qc;
    if (disc >= 0.0) {
      const double t = (-qb - std::sqrt(disc)) / qa;
      const double s = oa.dot(m) + t * d.dot(m);
      if (t >= 0.0 && s >= 0.0 && s <= length) best = std::min(best, t);
    }
  }
  return best;
}

// Entry distance into an oriented box (slab method); the origin is outside it.
double ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const PosedShape& s) {
  const Eigen::Vector3d lo = s.axes.transpose() * (o - s.a_m);
  const Eigen::Vector3d ld = s.axes.transpose() * d;
  double t_in = -kInf, t_out = kInf;
  for (int i = 0; i < 3; ++i) {
    const double h = s.half_size_m[i];
    if (std::abs(ld[i]) < 1e-300) {
      if (std::abs(lo[i]) > h) return kInf;
      continue;
    }
    double t1 = (-h - lo[i]) / ld[i];
    double t2 = (h - lo[i]) / ld[i];
    if (t1 > t2) std::swap(t1, t2);
    t_in = std::max(t_in, t1);
    t_out = std::min(t_out, t2);
  }
  if (t_out < t_in || t_out < 0.0) return kInf;
  return t_in >= 0.0 ? t_in : kInf;
}

bool contains(const PosedShape& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case ShapeKind::sphere:
      return (p - s.a_m).squaredNorm() < s.radius_m * s.radius_m;
    case ShapeKind::capsule: {
      const Eigen::Vector3d ab = s.b_m - s.a_m;
      const double len2 = ab.squaredNorm();
      const double k = len2 > 0.0 ? std::clamp((p - s.a_m).dot(ab) / len2, 0.0, 1.0) : 0.0;
      return (p - (s.a_m + k * ab)).squaredNorm() < s.radius_m * s.radius_m;
    }
    case ShapeKind::box: {
      const Eigen::Vector3d l = s.axes.transpose() * (p - s.a_m);
      return (l.cwiseAbs().array() < s.half_size_m.array()).all();
    }
  }
  return false;
}

double entry(const PosedShape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  switch (s.kind) {
    case ShapeKind::sphere:
      return ray_sphere(o, d, s.a_m, s.radius_m);
    case ShapeKind::capsule:
      return ray_capsule(o, d, s.a_m, s.b_m, s.radius_m);
    case ShapeKind::box:
      return ray_box(o, d, s);
  }
  return kInf;
}

// A sphere around the posed shape.
void bounding_sphere(const PosedShape& s, Eigen::Vector3d& centre, double& radius) {
  switch (s.kind) {
    case ShapeKind::sphere:
      centre = s.a_m;
      radius = s.radius_m;
      return;
    case ShapeKind::capsule:
      centre = 0.5 * (s.a_m + s.b_m);
      radius = 0.5 * (s.b_m - s.a_m).norm() + s.radius_m;
      return;
    case ShapeKind::box:
      centre = s.a_m;
      radius = s.half_size_m.norm();
      return;
  }
}

// The image coordinate range [lo, hi] (one axis) of a ball seen from the origin of the camera
// frame: `x` its centre's coordinate along that image axis, `z` along the optical axis. The
// rays through the ball have x/z within the two tangents from the origin to the ball's disc in
// the (x, z) plane. Returns false if the ball is entirely behind the camera.
bool ball_range(double x, double z, double r, double f, double c, int size, int& lo, int& hi) {
  lo = 0;
  hi = size - 1;
  if (z + r <= 0.0) return false;
  const double rho = std::hypot(x, z);
  if (rho <= r) return true;  // the camera is inside the disc: any direction
  const double theta = std::atan2(x, z);
  const double delta = std::asin(r / rho);
  constexpr double kHalfPi = 1.57079632679489661923;
  if (theta - delta >= kHalfPi || theta + delta <= -kHalfPi) return false;
  if (theta + delta < kHalfPi) {
    hi = std::min(hi, static_cast<int>(std::ceil(c + f * std::tan(theta + delta))) + 1);
  }
  if (theta - delta > -kHalfPi) {
    lo = std::max(lo, static_cast<int>(std::floor(c + f * std::tan(theta - delta))) - 1);
  }
  return lo <= hi;
}

}  // namespace

const char* shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere:
      return "sphere";
    case ShapeKind::capsule:
      return "capsule";
    case ShapeKind::box:
      return "box";
  }
  return "?";
}

std::vector<PosedShape> pose_shapes(const RobotModel& model, const JointVector& joints,
                                    const HeadAngles& head) {
  const std::vector<LinkShape>& shapes = model.description().shapes;
  // Link transforms, computed once per chain and only when a shape needs them.
  std::array<std::array<Eigen::Matrix4d, 3>, 5> t;
  std::array<bool, 5> have{};
  std::vector<PosedShape> out;
  out.reserve(shapes.size());
  for (const LinkShape& shape : shapes) {
    const LinkRef ref = link_ref(shape.link);
    PosedShape p;
    p.shape = &shape;
    p.kind = shape.kind;
    p.radius_m = shape.radius_m;
    p.half_size_m = shape.half_size_m;
    if (ref.chain < 0) {
      p.a_m = shape.a_m;
      p.b_m = shape.b_m;
      out.push_back(p);
      continue;
    }
    const auto c = static_cast<std::size_t>(ref.chain);
    if (!have[c]) {
      for (int k = 0; k < 3; ++k) {
        t[c][static_cast<std::size_t>(k)] =
            ref.chain == 4
                ? model.head_link_transform(head, k)
                : model.leg_link_transform(static_cast<Leg>(ref.chain),
                                           leg_angles(joints, static_cast<Leg>(ref.chain)), k);
      }
      have[c] = true;
    }
    const Eigen::Matrix4d& m = t[c][static_cast<std::size_t>(ref.index)];
    p.a_m = apply(m, shape.a_m);
    p.b_m = apply(m, shape.b_m);
    p.axes = m.topLeftCorner<3, 3>();
    out.push_back(p);
  }
  return out;
}

std::optional<ShapeHit> first_hit_shape(const std::vector<PosedShape>& shapes,
                                        const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                        double max_m) {
  std::optional<ShapeHit> best;
  for (const PosedShape& s : shapes) {
    if (contains(s, origin)) continue;
    const double t = entry(s, origin, dir);
    if (t <= max_m && (!best || t < best->distance_m)) best = ShapeHit{t, &s};
  }
  return best;
}

std::optional<double> first_hit(const std::vector<PosedShape>& shapes,
                                const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                double max_m) {
  if (auto hit = first_hit_shape(shapes, origin, dir, max_m)) return hit->distance_m;
  return std::nullopt;
}

bool segment_blocked(const std::vector<PosedShape>& shapes, const Eigen::Vector3d& from,
                     const Eigen::Vector3d& to, double end_clearance_m) {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (!(length > end_clearance_m)) return false;
  return first_hit(shapes, from, d / length, length - end_clearance_m).has_value();
}

bool Silhouette::empty() const {
  return std::none_of(mask.begin(), mask.end(), [](std::uint8_t m) { return m != 0; });
}

Silhouette shapes_silhouette(const std::vector<PosedShape>& shapes, const CameraPose& camera,
                             const PinholeIntrinsics& k, int width_px, int height_px,
                             const std::vector<PixelRect>* regions) {
  Silhouette out;
  out.width_px = std::max(0, width_px);
  out.height_px = std::max(0, height_px);
  out.mask.assign(static_cast<std::size_t>(out.width_px) * static_cast<std::size_t>(out.height_px),
                  0);
  if (out.mask.empty()) return out;
  const std::vector<PixelRect> whole = {PixelRect{0, 0, out.width_px - 1, out.height_px - 1}};
  const std::vector<PixelRect>& areas = regions != nullptr ? *regions : whole;
  const Eigen::Vector3d& o = camera.position_m;
  const Eigen::Matrix3d& axes = camera.axes;
  for (const PosedShape& s : shapes) {
    if (contains(s, o)) continue;  // the camera sits inside the head's shell
    Eigen::Vector3d centre;
    double radius = 0.0;
    bounding_sphere(s, centre, radius);
    const Eigen::Vector3d p = axes.transpose() * (centre - o);
    PixelRect box;
    if (!ball_range(p.x(), p.z(), radius, k.fx_px, k.cx_px, out.width_px, box.u_min, box.u_max) ||
        !ball_range(p.y(), p.z(), radius, k.fy_px, k.cy_px, out.height_px, box.v_min,
                    box.v_max)) {
      continue;
    }
    for (const PixelRect& area : areas) {
      const int u0 = std::max({box.u_min, area.u_min, 0});
      const int u1 = std::min({box.u_max, area.u_max, out.width_px - 1});
      const int v0 = std::max({box.v_min, area.v_min, 0});
      const int v1 = std::min({box.v_max, area.v_max, out.height_px - 1});
      for (int v = v0; v <= v1; ++v) {
        std::uint8_t* row = out.mask.data() + static_cast<std::size_t>(v) *
                                                  static_cast<std::size_t>(out.width_px);
        const double y = (v - k.cy_px) / k.fy_px;
        for (int u = u0; u <= u1; ++u) {
          if (row[u] != 0) continue;
          const Eigen::Vector3d ray_cam((u - k.cx_px) / k.fx_px, y, 1.0);
          const Eigen::Vector3d dir = axes * ray_cam.normalized();
          if (entry(s, o, dir) < kInf) row[u] = 1;
        }
      }
    }
  }
  return out;
}

Silhouette robot_silhouette(const RobotModel& model, const JointVector& joints,
                            const HeadAngles& head, const PinholeIntrinsics& intrinsics,
                            int width_px, int height_px) {
  return shapes_silhouette(pose_shapes(model, joints, head), model.camera_pose(head), intrinsics,
                           width_px, height_px);
}

std::vector<std::string> missing_link_shapes(const RobotDescription& description) {
  std::vector<std::string> required = {"trunk"};
  for (const char* leg : {"lf", "rf", "lh", "rh"}) {
    for (const char* part : {"_thigh", "_shank", "_paw"}) required.push_back(leg + std::string(part));
  }
  required.emplace_back("neck");
  required.emplace_back("head");
  std::vector<std::string> missing;
  for (const std::string& name : required) {
    const bool found = std::any_of(description.shapes.begin(), description.shapes.end(),
                                   [&](const LinkShape& s) { return s.name == name; });
    if (!found) missing.push_back(name);
  }
  return missing;
}

}  // namespace pawprint
