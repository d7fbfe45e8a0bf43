// SPDX-License-Identifier: Apache-2.0
// Running registered detectors over the generated scenes and scoring them against ground truth.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pawprint/core/detector.hpp"
#include "scene.hpp"

namespace pawprint::harness {

/// A registered detection plugin, configured with its defaults (plus `params_yaml`, a YAML map,
/// validated like a config file would be) and activated. Fails the test if that goes wrong.
std::unique_ptr<Detector> make_detector(const std::string& name,
                                        const std::string& params_yaml = "");

/// How one detector did on one frame. A case passes when every mark has its own detection within
/// `tolerance_px` of the ground-truth centre and nothing else is reported.
struct Outcome {
  bool pass = false;
  int found = 0;              ///< detections reported
  int matched = 0;            ///< marks with a detection within tolerance
  int false_positives = 0;    ///< detections that match no mark
  double worst_error_px = 0;  ///< largest centre error among matched marks
  int wrong_shape = 0;        ///< matched marks whose detection names the other shape
  std::vector<Detection> detections;
};
Outcome score(const scenes::Scene& scene, const std::vector<Detection>& detections,
              double tolerance_px = 1.0);

}  // namespace pawprint::harness
