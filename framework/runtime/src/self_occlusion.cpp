// SPDX-License-Identifier: Apache-2.0
#include "pawprint/runtime/self_occlusion.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "pawprint/kinematics/camera_geometry.hpp"

namespace pawprint {
namespace {

PixelRect grown(const PixelBox& b, int by, int width_px, int height_px) {
  return PixelRect{std::max(0, b.u_min - by), std::max(0, b.v_min - by),
                   std::min(width_px - 1, b.u_max + by), std::min(height_px - 1, b.v_max + by)};
}

bool touches_border(const PixelBox& b, int width_px, int height_px) {
  return b.u_min <= 0 || b.v_min <= 0 || b.u_max >= width_px - 1 || b.v_max >= height_px - 1;
}

}  // namespace

std::vector<PixelRect> occlusion_regions(const std::vector<Detection>& detections, int width_px,
                                         int height_px, const SelfOcclusionSettings& settings) {
  std::vector<PixelRect> out;
  for (const Detection& d : detections) {
    if (d.box.u_max < d.box.u_min || d.box.v_max < d.box.v_min) continue;
    out.push_back(grown(d.box, settings.grow_px + settings.touch_px, width_px, height_px));
  }
  return out;
}

void classify_occlusion(std::vector<Detection>& detections, const Image& accepted_mask,
                        const Silhouette& silhouette, const RobotPartAt& part_at,
                        const SelfOcclusionSettings& settings) {
  const int w = accepted_mask.width;
  const int h = accepted_mask.height;
  const int t = std::max(0, settings.touch_px);
  for (Detection& d : detections) {
    d.partly_hidden = false;
    d.hidden_by.clear();
    if (d.box.u_max < d.box.u_min || d.box.v_max < d.box.v_min) continue;
    const PixelRect r = grown(d.box, settings.grow_px, w, h);
    // The silhouette pixels within touch_px of an accepted pixel of the detection, each once.
    const PixelRect near = grown(d.box, settings.grow_px + t, w, h);
    const int nw = near.u_max - near.u_min + 1;
    std::vector<std::uint8_t> touched(
        static_cast<std::size_t>(std::max(0, nw) * std::max(0, near.v_max - near.v_min + 1)), 0);
    std::vector<std::pair<int, int>> touching;
    for (int v = r.v_min; v <= r.v_max; ++v) {
      const std::uint8_t* row = accepted_mask.row(v);
      for (int u = r.u_min; u <= r.u_max; ++u) {
        if (row[u] == 0) continue;
        for (int dv = -t; dv <= t; ++dv)
          for (int du = -t; du <= t; ++du) {
            const int su = u + du, sv = v + dv;
            if (!silhouette.at(su, sv)) continue;
            std::uint8_t& seen =
                touched[static_cast<std::size_t>((sv - near.v_min) * nw + (su - near.u_min))];
            if (seen == 0) touching.emplace_back(su, sv);
            seen = 1;
          }
      }
    }
    if (!touching.empty()) {
      // Named after the part seen at most of the touching pixels (at most 64 looked at).
      std::vector<std::pair<std::string, int>> votes;
      const std::size_t step = std::max<std::size_t>(1, touching.size() / 64);
      for (std::size_t i = 0; i < touching.size(); i += step) {
        std::string part = part_at ? part_at(touching[i].first, touching[i].second) : "";
        if (part.empty()) part = "body";
        auto it = std::find_if(votes.begin(), votes.end(),
                               [&](const auto& e) { return e.first == part; });
        if (it == votes.end())
          votes.emplace_back(part, 1);
        else
          ++it->second;
      }
      const auto most =
          std::max_element(votes.begin(), votes.end(),
                           [](const auto& a, const auto& b) { return a.second < b.second; });
      d.partly_hidden = true;
      d.hidden_by = std::string(kHiddenByRobotPrefix) + most->first;
    } else if (touches_border(d.box, w, h)) {
      d.partly_hidden = true;
      d.hidden_by = "image edge";
    }
  }
}

void mark_self_occlusion(std::vector<Detection>& detections, const Image& accepted_mask,
                         const RobotModel& model, const JointVector& joints, const HeadAngles& head,
                         const SelfOcclusionSettings& settings) {
  if (detections.empty()) return;
  const int w = accepted_mask.width;
  const int h = accepted_mask.height;
  Silhouette silhouette;
  silhouette.width_px = w;
  silhouette.height_px = h;
  std::vector<PosedShape> posed;
  CameraPose camera;
  PinholeIntrinsics k = model.camera().intrinsics();
  if (!model.description().shapes.empty() && w > 0 && h > 0) {
    // A frame of another size than the description's camera (a scaled layer): scale the focal
    // lengths and the centre with it (pixel centres at integer coordinates).
    if (k.width_px > 0 && k.height_px > 0 && (k.width_px != w || k.height_px != h)) {
      const double sx = static_cast<double>(w) / k.width_px;
      const double sy = static_cast<double>(h) / k.height_px;
      k.fx_px *= sx;
      k.fy_px *= sy;
      k.cx_px = (k.cx_px + 0.5) * sx - 0.5;
      k.cy_px = (k.cy_px + 0.5) * sy - 0.5;
      k.width_px = w;
      k.height_px = h;
    }
    posed = pose_shapes(model, joints, head);
    camera = model.camera_pose(head);
    const std::vector<PixelRect> regions = occlusion_regions(detections, w, h, settings);
    silhouette = shapes_silhouette(posed, camera, k, w, h, &regions);
  } else {
    silhouette.mask.assign(static_cast<std::size_t>(std::max(0, w) * std::max(0, h)), 0);
  }
  const RobotPartAt part_at = [&](int u, int v) -> std::string {
    const Eigen::Vector3d dir = camera.axes * pixel_ray(k, Eigen::Vector2d(u, v));
    const auto hit = first_hit_shape(posed, camera.position_m, dir, 1e3);
    return hit ? hit->shape->shape->name : std::string();
  };
  classify_occlusion(detections, accepted_mask, silhouette, part_at, settings);
}

std::vector<Detection> detect_with_self_occlusion(Detector& detector, const CameraFrame& frame,
                                                  const RobotModel& model,
                                                  const JointVector& joints,
                                                  const SelfOcclusionSettings& settings) {
  Image accepted;
  std::vector<Detection> found = detector.detect(frame, &accepted);
  if (found.empty()) return found;
  if (accepted.empty() || accepted.format != PixelFormat::mono8) {
    accepted = Image::make(frame.image.width, frame.image.height, PixelFormat::mono8);
  }
  mark_self_occlusion(found, accepted, model, joints, frame.head, settings);
  return found;
}

}  // namespace pawprint
