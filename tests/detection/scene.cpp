// SPDX-License-Identifier: Apache-2.0
#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Dense>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

namespace pawprint::scenes {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSupersample = 8;
double rad(double deg) { return deg * kPi / 180.0; }

cv::Vec3f floor_colour(Floor floor, int u, int v) {
  switch (floor) {
    case Floor::grey:
      return {128, 128, 128};
    case Floor::green: {
      const float f = static_cast<float>(1.0 + 0.06 * std::sin(u / 17.0) * std::sin(v / 13.0));
      return {55 * f, 135 * f, 65 * f};
    }
    case Floor::wood: {
      const double g = v + 5.0 * std::sin(u / 29.0 + 0.3 * std::sin(v / 11.0));
      const double s = 0.5 + 0.5 * std::sin(2 * kPi * g / 11.0);
      double f = 0.82 + 0.22 * s;
      if ((u + 7) % 41 < 2) f *= 0.7;  // seams between planks
      return {static_cast<float>(170 * f), static_cast<float>(118 * f), static_cast<float>(66 * f)};
    }
    case Floor::checker: {
      const double c = std::cos(rad(20));
      const double s = std::sin(rad(20));
      const double a = (u * c - v * s) / 14.0;
      const double b = (u * s + v * c) / 14.0;
      const bool dark = (static_cast<long>(std::floor(a)) + static_cast<long>(std::floor(b))) & 1;
      return dark ? cv::Vec3f{45, 45, 50} : cv::Vec3f{225, 225, 220};
    }
    case Floor::terracotta: {
      // Reddish-brown tiles with grey grout: close to the mark's hue, much less saturated.
      if (u % 26 < 2 || v % 26 < 2) return {150, 145, 135};
      const float f = static_cast<float>(1.0 + 0.05 * std::sin(u / 7.0 + v / 11.0));
      return {172 * f, 88 * f, 62 * f};
    }
    case Floor::red_carpet: {
      const float f = static_cast<float>(1.0 + 0.08 * std::sin(u / 3.0) * std::sin(v / 4.0));
      return {150 * f, 36 * f, 40 * f};
    }
  }
  return {0, 0, 0};
}

// The object's coverage of every pixel, in [0, 1]: texture drawn with OpenCV, warped with the
// camera homography onto a supersampled canvas, area-averaged down.
cv::Mat coverage(const FlatObject& object, const Camera& camera, const Eigen::Matrix3d& h) {
  const std::vector<Eigen::Vector2d> outline = projected_outline(object, camera, 64);
  double extent = 0;
  for (const auto& p : outline) {
    for (const auto& q : outline) extent = std::max(extent, (p - q).norm());
  }
  // About one texel per supersampled pixel where the object is largest in the image.
  const int tex = std::clamp(static_cast<int>(extent * kSupersample * 1.25 * 1.5), 256, 4096);
  const double texels_per_m = tex / (1.25 * object.size_m * std::max(1.0, object.aspect));
  const double c = (tex - 1) / 2.0;
  cv::Mat texture(tex, tex, CV_8UC1, cv::Scalar(0));
  constexpr int kShift = 8;
  const double one = 1 << kShift;
  const double half = object.size_m / 2 * texels_per_m;
  if (object.shape == Shape::square) {
    std::vector<cv::Point> corners;
    for (auto [du, dv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      corners.emplace_back(static_cast<int>(std::lround((c + du * half) * one)),
                           static_cast<int>(std::lround((c + dv * half * object.aspect) * one)));
    }
    cv::fillConvexPoly(texture, corners, cv::Scalar(255), cv::LINE_8, kShift);
  } else {
    cv::circle(
        texture,
        cv::Point(static_cast<int>(std::lround(c * one)), static_cast<int>(std::lround(c * one))),
        static_cast<int>(std::lround(half * one)), cv::Scalar(255), cv::FILLED, cv::LINE_8, kShift);
  }
  // texel → object plane (metres, y up) → image pixel → supersampled pixel of the region of
  // interest (the object's bounding box in whole pixels, clipped to the frame).
  double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
  for (const auto& p : projected_outline(object, camera, 256)) {
    u_lo = std::min(u_lo, p.x());
    u_hi = std::max(u_hi, p.x());
    v_lo = std::min(v_lo, p.y());
    v_hi = std::max(v_hi, p.y());
  }
  const int u0 = std::max(0, static_cast<int>(std::floor(u_lo)) - 2);
  const int v0 = std::max(0, static_cast<int>(std::floor(v_lo)) - 2);
  const int u1 = std::min(camera.width - 1, static_cast<int>(std::ceil(u_hi)) + 2);
  const int v1 = std::min(camera.height - 1, static_cast<int>(std::ceil(v_hi)) + 2);
  cv::Mat alpha(camera.height, camera.width, CV_32F, cv::Scalar(0));
  if (u0 > u1 || v0 > v1) return alpha;
  Eigen::Matrix3d s;
  s << 1 / texels_per_m, 0, -c / texels_per_m, 0, -1 / texels_per_m, c / texels_per_m, 0, 0, 1;
  Eigen::Matrix3d a;
  a << kSupersample, 0, (kSupersample - 1) / 2.0 - kSupersample * u0, 0, kSupersample,
      (kSupersample - 1) / 2.0 - kSupersample * v0, 0, 0, 1;
  const Eigen::Matrix3d m = a * h * s;
  cv::Mat mcv;
  cv::eigen2cv(m, mcv);
  const int roi_w = u1 - u0 + 1;
  const int roi_h = v1 - v0 + 1;
  cv::Mat big;
  cv::warpPerspective(texture, big, mcv, cv::Size(roi_w * kSupersample, roi_h * kSupersample),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat small;
  cv::resize(big, small, cv::Size(roi_w, roi_h), 0, 0, cv::INTER_AREA);
  small.convertTo(alpha(cv::Rect(u0, v0, roi_w, roi_h)), CV_32F, 1.0 / 255.0);
  return alpha;
}

void composite(cv::Mat& img, const cv::Mat& alpha, const vision::Rgb& colour, double gain) {
  const cv::Vec3f col(static_cast<float>(colour.r * gain), static_cast<float>(colour.g * gain),
                      static_cast<float>(colour.b * gain));
  for (int v = 0; v < img.rows; ++v) {
    auto* p = img.ptr<cv::Vec3f>(v);
    const float* a = alpha.ptr<float>(v);
    for (int u = 0; u < img.cols; ++u) p[u] = p[u] * (1.0f - a[u]) + col * a[u];
  }
}

}  // namespace

const char* shape_name(Shape shape) { return shape == Shape::square ? "square" : "disc"; }

const char* floor_name(Floor floor) {
  switch (floor) {
    case Floor::grey:
      return "grey";
    case Floor::green:
      return "green";
    case Floor::wood:
      return "wood";
    case Floor::checker:
      return "checker";
    case Floor::terracotta:
      return "terracotta";
    case Floor::red_carpet:
      return "red_carpet";
  }
  return "?";
}

Eigen::Matrix3d object_homography(const FlatObject& o, const Camera& cam) {
  const double th = rad(o.depression_deg);
  const double d = o.distance_m;
  const double ps = rad(o.yaw_deg);
  // World: floor z = 0, object centre at the origin, camera behind it (-x) and above it (+z).
  // Camera axes (rows of r): x right = world -y, y down, z along the line of sight.
  Eigen::Matrix3d r;
  r << 0, -1, 0, -std::sin(th), 0, -std::cos(th), std::cos(th), 0, -std::sin(th);
  const Eigen::Vector3d centre(-d * std::cos(th), 0, d * std::sin(th));
  Eigen::Matrix3d m;
  m.col(0) = r.col(0);
  m.col(1) = r.col(1);
  m.col(2) = -r * centre;
  Eigen::Matrix3d k;
  k << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1;
  Eigen::Matrix3d yaw;
  yaw << std::cos(ps), -std::sin(ps), 0, std::sin(ps), std::cos(ps), 0, 0, 0, 1;
  // Moving the principal point puts the object's centre where the scene wants it (the view of
  // a camera turned slightly: still an exact perspective image of the flat object).
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = o.at_px.x() - cam.cx;
  shift(1, 2) = o.at_px.y() - cam.cy;
  return shift * k * m * yaw;
}

std::vector<Eigen::Vector2d> projected_outline(const FlatObject& object, const Camera& camera,
                                               int n) {
  const Eigen::Matrix3d h = object_homography(object, camera);
  auto project = [&](double x, double y) {
    const Eigen::Vector3d p = h * Eigen::Vector3d(x, y, 1);
    return Eigen::Vector2d(p.x() / p.z(), p.y() / p.z());
  };
  std::vector<Eigen::Vector2d> out;
  const double half = object.size_m / 2;
  if (object.shape == Shape::square) {
    for (auto [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
      out.push_back(project(x * half, y * half * object.aspect));
  } else {
    for (int i = 0; i < n; ++i) {
      const double t = 2 * kPi * i / n;
      out.push_back(project(half * std::cos(t), half * std::sin(t)));
    }
  }
  return out;
}

Eigen::Vector2d polygon_centroid(const std::vector<Eigen::Vector2d>& poly, double* area_out) {
  double a = 0;
  Eigen::Vector2d c(0, 0);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    a += cross;
    c += (p + q) * cross;
  }
  a /= 2;
  if (area_out != nullptr) *area_out = std::abs(a);
  return c / (6 * a);
}

Scene render(const SceneSpec& spec) {
  const Camera& cam = spec.camera;
  cv::Mat img(cam.height, cam.width, CV_32FC3);
  for (int v = 0; v < cam.height; ++v) {
    auto* p = img.ptr<cv::Vec3f>(v);
    for (int u = 0; u < cam.width; ++u) p[u] = floor_colour(spec.floor, u, v);
  }
  Scene scene;
  scene.spec = spec;
  for (const FlatObject& d : spec.distractors) {
    composite(img, coverage(d, cam, object_homography(d, cam)), d.colour, 1.0);
  }
  std::vector<cv::Mat> alphas;
  for (const FlatObject& m : spec.marks) {
    alphas.push_back(coverage(m, cam, object_homography(m, cam)));
    composite(img, alphas.back(), m.colour, 1.0);
  }
  // Reflected light (a uniform level or a left-to-right ramp); the light sources below are
  // emissive.
  for (int v = 0; v < cam.height; ++v) {
    auto* p = img.ptr<cv::Vec3f>(v);
    for (int u = 0; u < cam.width; ++u) {
      const double t = cam.width > 1 ? static_cast<double>(u) / (cam.width - 1) : 0.0;
      const double level =
          spec.light_right >= 0 ? spec.light + t * (spec.light_right - spec.light) : spec.light;
      p[u] *= static_cast<float>(level);
    }
  }
  for (const LightBlob& b : spec.lights) {
    cv::Mat alpha(cam.height, cam.width, CV_32F);
    for (int v = 0; v < cam.height; ++v) {
      float* a = alpha.ptr<float>(v);
      for (int u = 0; u < cam.width; ++u) {
        const double d = std::hypot(u - b.at_px.x(), v - b.at_px.y());
        const double edge = b.radius_px / 2;
        a[u] = d <= b.radius_px ? 1.0f
               : d >= b.radius_px + edge
                   ? 0.0f
                   : static_cast<float>(0.5 * (1 + std::cos(kPi * (d - b.radius_px) / edge)));
      }
    }
    composite(img, alpha, b.colour, 1.0);
  }
  if (spec.motion_blur_px > 1) {
    // The camera moved during the exposure: a horizontal smear, applied to the marks' coverage
    // too, so the truth is the centroid of what the camera saw.
    const cv::Size k(spec.motion_blur_px, 1);
    cv::blur(img, img, k, cv::Point(-1, -1), cv::BORDER_REPLICATE);
    for (cv::Mat& a : alphas) cv::blur(a, a, k, cv::Point(-1, -1), cv::BORDER_CONSTANT);
  }
  for (std::size_t i = 0; i < spec.marks.size(); ++i) {
    const FlatObject& m = spec.marks[i];
    const cv::Mat& alpha = alphas[i];
    Truth t;
    t.shape = m.shape;
    t.homography = object_homography(m, cam);
    const Eigen::Vector3d pc = t.homography * Eigen::Vector3d(0, 0, 1);
    t.projected_centre_px = Eigen::Vector2d(pc.x() / pc.z(), pc.y() / pc.z());
    double sum = 0, su = 0, sv = 0;
    for (int v = 0; v < alpha.rows; ++v) {
      const float* a = alpha.ptr<float>(v);
      for (int u = 0; u < alpha.cols; ++u) {
        sum += a[u];
        su += a[u] * u;
        sv += a[u] * v;
      }
    }
    if (sum <= 0) {
      throw std::logic_error("scene '" + spec.name + "': a mark is entirely out of the frame");
    }
    t.area_px = sum;
    t.centre_px = Eigen::Vector2d(su / sum, sv / sum);
    double whole = 0;
    polygon_centroid(projected_outline(m, cam), &whole);
    t.visible_fraction = std::min(1.0, sum / whole);
    scene.truth.push_back(t);
  }
  std::mt19937 rng(spec.seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(spec.noise_sigma));
  scene.rgb = Image::make(cam.width, cam.height, PixelFormat::rgb8);
  for (int v = 0; v < cam.height; ++v) {
    const auto* p = img.ptr<cv::Vec3f>(v);
    std::uint8_t* out = scene.rgb.row(v);
    for (int u = 0; u < cam.width; ++u) {
      for (int ch = 0; ch < 3; ++ch) {
        const float x = p[u][ch] + (spec.noise_sigma > 0 ? noise(rng) : 0.0f);
        out[3 * u + ch] = static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
      }
    }
  }
  return scene;
}

const std::vector<Scene>& standard_set() {
  static const std::vector<Scene> scenes = [] {
    std::vector<Scene> out;
    for (const SceneSpec& spec : standard_scenes()) out.push_back(render(spec));
    return out;
  }();
  return scenes;
}

std::vector<SceneSpec> standard_scenes() {
  std::vector<SceneSpec> out;
  auto add = [&](SceneSpec s) {
    s.seed = static_cast<std::uint32_t>(out.size() + 1);
    out.push_back(std::move(s));
  };
  auto mark = [](Shape shape, double size_m, double distance_m, Eigen::Vector2d at = {103.5, 79.5},
                 double depression_deg = 50, double yaw_deg = 0) {
    FlatObject m;
    m.shape = shape;
    m.size_m = size_m;
    m.distance_m = distance_m;
    m.at_px = at;
    m.depression_deg = depression_deg;
    m.yaw_deg = yaw_deg;
    return m;
  };
  auto scene = [](std::string group, std::string name) {
    SceneSpec s;
    s.group = std::move(group);
    s.name = std::move(name);
    return s;
  };
  const Shape shapes[] = {Shape::square, Shape::disc};

  for (Shape sh : shapes) {
    for (double d : {0.10, 0.15, 0.20, 0.30, 0.40}) {
      SceneSpec s = scene("distance", std::string(shape_name(sh)) + "_3cm_at_" +
                                          std::to_string(static_cast<int>(d * 100)) + "cm");
      s.marks.push_back(mark(sh, 0.03, d, {101.3, 83.7}));
      add(s);
    }
  }
  for (Shape sh : shapes) {
    for (auto [size, d] : {std::pair{0.02, 0.35}, {0.025, 0.25}, {0.04, 0.25}}) {
      SceneSpec s = scene("size", std::string(shape_name(sh)) + "_" +
                                      std::to_string(static_cast<int>(size * 1000)) + "mm_at_" +
                                      std::to_string(static_cast<int>(d * 100)) + "cm");
      s.marks.push_back(mark(sh, size, d, {96.6, 71.2}));
      add(s);
    }
  }
  for (Shape sh : shapes) {
    for (Eigen::Vector2d at : {Eigen::Vector2d{22.4, 19.8}, Eigen::Vector2d{186.1, 141.3},
                               Eigen::Vector2d{27.7, 135.2}}) {
      SceneSpec s = scene("position", std::string(shape_name(sh)) + "_at_" +
                                          std::to_string(static_cast<int>(at.x())) + "_" +
                                          std::to_string(static_cast<int>(at.y())));
      s.marks.push_back(mark(sh, 0.03, 0.25, at));
      add(s);
    }
  }
  for (double dep : {25.0, 35.0, 65.0, 85.0}) {
    for (Shape sh : shapes) {
      SceneSpec s = scene("perspective", std::string(shape_name(sh)) + "_depression_" +
                                             std::to_string(static_cast<int>(dep)) + "deg");
      s.marks.push_back(mark(sh, 0.03, 0.15, {110.2, 88.9}, dep, sh == Shape::square ? 20 : 0));
      add(s);
    }
  }
  for (double yaw : {15.0, 30.0, 45.0}) {
    SceneSpec s =
        scene("perspective", "square_yaw_" + std::to_string(static_cast<int>(yaw)) + "deg_near");
    s.marks.push_back(mark(Shape::square, 0.04, 0.12, {99.1, 76.4}, 40, yaw));
    add(s);
  }
  for (Shape sh : shapes) {
    for (auto [label, at] : {std::pair{"left", Eigen::Vector2d{-2.0, 70.3}},
                             {"bottom", Eigen::Vector2d{120.6, 161.5}},
                             {"corner", Eigen::Vector2d{206.2, 158.1}},
                             {"top", Eigen::Vector2d{60.4, 3.2}}}) {
      SceneSpec s = scene("partial", std::string(shape_name(sh)) + "_cut_" + label);
      s.marks.push_back(mark(sh, 0.035, 0.2, at));
      add(s);
    }
  }
  for (Floor f : {Floor::grey, Floor::wood}) {
    for (double light : {0.45, 1.3}) {
      for (Shape sh : shapes) {
        SceneSpec s = scene("lighting", std::string(shape_name(sh)) +
                                            (light < 1 ? "_dim_" : "_bright_") + floor_name(f));
        s.floor = f;
        s.light = light;
        s.noise_sigma = 4;
        s.marks.push_back(mark(sh, 0.03, 0.2, {93.8, 90.1}));
        add(s);
      }
    }
  }
  for (double sigma : {8.0, 12.0}) {
    for (Shape sh : shapes) {
      SceneSpec s = scene("noise", std::string(shape_name(sh)) + "_noise_" +
                                       std::to_string(static_cast<int>(sigma)));
      s.noise_sigma = sigma;
      s.marks.push_back(mark(sh, 0.03, 0.25, {108.7, 77.7}));
      add(s);
    }
  }
  for (Floor f : {Floor::green, Floor::wood, Floor::checker}) {
    for (Shape sh : shapes) {
      SceneSpec s = scene("floor", std::string(shape_name(sh)) + "_on_" + floor_name(f));
      s.floor = f;
      s.marks.push_back(mark(sh, 0.03, 0.2, {104.9, 82.3}));
      add(s);
    }
  }
  for (Floor f : {Floor::grey, Floor::wood}) {
    for (Shape sh : shapes) {
      SceneSpec s = scene("light", std::string(shape_name(sh)) + "_with_light_on_" + floor_name(f));
      s.floor = f;
      s.marks.push_back(mark(sh, 0.03, 0.2, {70.5, 90.2}));
      s.lights.push_back(LightBlob{{150.0, 60.0}, 14});
      add(s);
    }
  }
  for (Floor f : {Floor::grey, Floor::wood, Floor::checker}) {
    SceneSpec s = scene("light", std::string("light_only_on_") + floor_name(f));
    s.floor = f;
    s.lights.push_back(LightBlob{{98.0, 72.0}, 16});
    s.lights.push_back(LightBlob{{30.0, 130.0}, 7});
    add(s);
  }
  {
    SceneSpec s = scene("light", "light_only_bright_room");
    s.light = 1.3;
    s.lights.push_back(LightBlob{{120.0, 50.0}, 20, {255, 235, 225}});
    add(s);
  }
  auto distractor = [&](Shape sh, vision::Rgb colour, Eigen::Vector2d at, double size = 0.035) {
    FlatObject d = mark(sh, size, 0.2, at);
    d.colour = colour;
    return d;
  };
  {
    SceneSpec s = scene("distractor", "square_and_orange_disc");
    s.marks.push_back(mark(Shape::square, 0.03, 0.2, {60.3, 100.2}));
    s.distractors.push_back(distractor(Shape::disc, kOrange, {150.0, 70.0}));
    add(s);
  }
  {
    SceneSpec s = scene("distractor", "disc_and_pink_square");
    s.marks.push_back(mark(Shape::disc, 0.03, 0.2, {150.6, 99.4}));
    s.distractors.push_back(distractor(Shape::square, kPink, {55.0, 60.0}));
    add(s);
  }
  {
    SceneSpec s = scene("distractor", "disc_orange_and_pink_on_wood");
    s.floor = Floor::wood;
    s.marks.push_back(mark(Shape::disc, 0.03, 0.2, {104.1, 120.3}));
    s.distractors.push_back(distractor(Shape::square, kOrange, {45.0, 50.0}));
    s.distractors.push_back(distractor(Shape::disc, kPink, {165.0, 45.0}));
    add(s);
  }
  for (double light : {1.0, 0.45, 1.3}) {
    for (auto [label, colour] : {std::pair{"orange", kOrange}, {"pink", kPink}}) {
      for (Shape sh : shapes) {
        SceneSpec s = scene("distractor", std::string(label) + "_" + shape_name(sh) + "_only" +
                                              (light < 1 ? "_dim" : (light > 1 ? "_bright" : "")));
        s.light = light;
        s.noise_sigma = 4;
        s.distractors.push_back(distractor(sh, colour, {100.0, 85.0}));
        add(s);
      }
    }
  }
  for (Floor f : {Floor::grey, Floor::green, Floor::wood, Floor::checker}) {
    for (double light : {0.45, 1.0, 1.3}) {
      SceneSpec s = scene("none", std::string("empty_") + floor_name(f) +
                                      (light < 1 ? "_dim" : (light > 1 ? "_bright" : "")));
      s.floor = f;
      s.light = light;
      s.noise_sigma = 4;
      add(s);
    }
    SceneSpec s = scene("none", std::string("empty_") + floor_name(f) + "_noise_12");
    s.floor = f;
    s.noise_sigma = 12;
    add(s);
  }
  {
    SceneSpec s = scene("several", "square_and_disc");
    s.marks.push_back(mark(Shape::square, 0.03, 0.2, {50.2, 60.7}));
    s.marks.push_back(mark(Shape::disc, 0.03, 0.25, {160.4, 110.1}));
    add(s);
  }
  {
    SceneSpec s = scene("several", "three_marks_on_wood");
    s.floor = Floor::wood;
    s.marks.push_back(mark(Shape::disc, 0.035, 0.2, {40.3, 40.6}));
    s.marks.push_back(mark(Shape::square, 0.03, 0.25, {160.8, 50.2}));
    s.marks.push_back(mark(Shape::disc, 0.025, 0.3, {110.1, 130.4}));
    add(s);
  }
  // Hard cases, built to find each detector's limits.
  {
    SceneSpec s = scene("hard", "square_15mm_at_40cm");
    s.marks.push_back(mark(Shape::square, 0.015, 0.4, {120.3, 60.6}));
    add(s);
  }
  {
    SceneSpec s = scene("hard", "disc_15mm_at_40cm");
    s.marks.push_back(mark(Shape::disc, 0.015, 0.4, {120.3, 60.6}));
    add(s);
  }
  for (Shape sh : shapes) {
    SceneSpec s = scene("hard", std::string(shape_name(sh)) + "_very_dim");
    s.light = 0.22;
    s.noise_sigma = 3;
    s.marks.push_back(mark(sh, 0.03, 0.2, {88.4, 77.1}));
    add(s);
  }
  for (Shape sh : shapes) {
    SceneSpec s = scene("hard", std::string(shape_name(sh)) + "_noise_25");
    s.noise_sigma = 25;
    s.marks.push_back(mark(sh, 0.03, 0.2, {111.6, 86.2}));
    add(s);
  }
  for (Shape sh : shapes) {
    SceneSpec s = scene("hard", std::string(shape_name(sh)) + "_on_terracotta");
    s.floor = Floor::terracotta;
    s.noise_sigma = 4;
    s.marks.push_back(mark(sh, 0.03, 0.2, {97.2, 83.3}));
    add(s);
  }
  for (Shape sh : shapes) {
    SceneSpec s = scene("hard", std::string(shape_name(sh)) + "_on_red_carpet");
    s.floor = Floor::red_carpet;
    s.marks.push_back(mark(sh, 0.03, 0.2, {97.2, 83.3}));
    add(s);
  }
  {
    SceneSpec s = scene("hard", "empty_terracotta");
    s.floor = Floor::terracotta;
    s.noise_sigma = 4;
    add(s);
  }
  {
    // A strip of red tape is not a mark.
    SceneSpec s = scene("hard", "red_strip_only");
    FlatObject strip = mark(Shape::square, 0.006, 0.2, {100.0, 80.0}, 50, 30);
    strip.aspect = 8;
    strip.colour = kRed;
    s.distractors.push_back(strip);
    add(s);
  }
  {
    SceneSpec s = scene("hard", "square_and_red_strip");
    FlatObject strip = mark(Shape::square, 0.006, 0.2, {150.0, 60.0}, 50, 30);
    strip.aspect = 8;
    strip.colour = kRed;
    s.distractors.push_back(strip);
    s.marks.push_back(mark(Shape::square, 0.03, 0.2, {60.5, 100.4}));
    add(s);
  }
  {
    SceneSpec s = scene("hard", "square_and_disc_touching");
    // 3 cm at 20 cm is 28.8 px wide: the disc touches the square's side.
    s.marks.push_back(mark(Shape::square, 0.03, 0.2, {88.0, 80.3}));
    s.marks.push_back(mark(Shape::disc, 0.03, 0.2, {116.6, 80.3}));
    add(s);
  }
  for (Shape sh : shapes) {
    SceneSpec s = scene("hard", std::string(shape_name(sh)) + "_motion_blur_9px");
    s.motion_blur_px = 9;
    s.marks.push_back(mark(sh, 0.03, 0.2, {101.7, 79.4}));
    add(s);
  }
  for (Shape sh : shapes) {
    SceneSpec s = scene("hard", std::string(shape_name(sh)) + "_light_ramp");
    s.light = 0.3;
    s.light_right = 1.4;
    s.noise_sigma = 4;
    s.marks.push_back(mark(sh, 0.03, 0.2, {45.2, 85.7}));
    s.marks.push_back(mark(sh, 0.03, 0.2, {165.8, 70.1}));
    add(s);
  }
  return out;
}

}  // namespace pawprint::scenes
