// SPDX-License-Identifier: Apache-2.0
#include "detector_harness.hpp"

#include <gtest/gtest.h>

#include "configured_plugin.hpp"

namespace pawprint::harness {

std::unique_ptr<Detector> make_detector(const std::string& name, const std::string& params_yaml) {
  return test::configured_plugin<Detector>(name, params_yaml);
}

Outcome score(const scenes::Scene& scene, const std::vector<Detection>& detections,
              double tolerance_px) {
  Outcome o;
  o.found = static_cast<int>(detections.size());
  o.detections = detections;
  std::vector<bool> used(detections.size(), false);
  for (const scenes::Truth& t : scene.truth) {
    int best = -1;
    double best_error = tolerance_px;
    for (std::size_t i = 0; i < detections.size(); ++i) {
      const double e = (detections[i].centre_px - t.centre_px).norm();
      if (!used[i] && e <= best_error) {
        best = static_cast<int>(i);
        best_error = e;
      }
    }
    if (best >= 0) {
      used[best] = true;
      ++o.matched;
      const std::string& shape = detections[best].shape;
      o.wrong_shape += !shape.empty() && shape != scenes::shape_name(t.shape);
      o.worst_error_px = std::max(o.worst_error_px, best_error);
    }
  }
  for (bool u : used) o.false_positives += !u;
  o.pass = o.matched == static_cast<int>(scene.truth.size()) && o.false_positives == 0;
  return o;
}

}  // namespace pawprint::harness
