// SPDX-License-Identifier: Apache-2.0
// The `hough_shape` detection plugin: edges, then circles (Hough) and quadrilaterals (contours),
// optionally gated by the mark colour (see hough_shape_core.hpp and README.md).
#include <optional>
#include <stdexcept>

#include "pawprint/core/errors.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/hough_shape/hough_shape_core.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::hough_shape {

class HoughShapeDetector final : public Detector {
 public:
  static SettingsSchema<HoughShapeSettings> settings_schema() {
    using S = HoughShapeSettings;
    SettingsSchema<S> s;
    s.choice("channel", &S::channel,
             {{"redness", EvidenceChannel::redness}, {"luma", EvidenceChannel::luma}},
             "image the edges are taken from: redness = Cr (only reddish things have edges), "
             "luma = Y (every edge; relies on the colour gate)");
    s.number("blur_sigma_px", &S::blur_sigma_px,
             "Gaussian blur before edges, 5-tap separable kernel (0: none)")
        .range(0.0, 2.0);
    s.integer("canny_high", &S::canny_high,
              "Canny upper threshold on the 3×3 Sobel gradient (lower = half); also HoughCircles' "
              "param1")
        .range(1, 1000);
    s.boolean("discs", &S::discs, "look for discs (Hough circles)");
    s.boolean("squares", &S::squares, "look for squares (quadrilateral contours)");
    s.integer("min_radius_px", &S::min_radius_px, "smallest disc radius").range(1, 200);
    s.integer("max_radius_px", &S::max_radius_px, "largest disc radius").range(1, 400);
    s.integer("circle_votes", &S::circle_votes,
              "HoughCircles accumulator threshold (param2): lower finds more, and more false, "
              "circles")
        .range(1, 1000);
    s.number("min_distance_px", &S::min_distance_px, "least distance between two circle centres")
        .range(1.0, 1000.0);
    s.integer("min_area_px", &S::min_area_px, "smallest mark, in pixels of the visible shape")
        .range(1, 1 << 24);
    s.integer("max_area_px", &S::max_area_px, "largest mark, in pixels").range(1, 1 << 24);
    s.number("polygon_epsilon", &S::polygon_epsilon,
             "corner-finding tolerance (approxPolyDP), as a fraction of the contour's perimeter")
        .range(0.005, 0.3);
    s.number("min_edge_support", &S::min_edge_support,
             "fraction of a shape's outline that must lie on an edge")
        .range(0.0, 1.0);
    s.boolean("color_gate", &S::color_gate,
              "keep only shapes whose pixels mostly pass the mark colour test");
    s.number("gate_min_fraction", &S::gate_min_fraction,
             "with the colour gate: least fraction of the shape's pixels of the mark colour")
        .range(0.0, 1.0);
    s.integer("max_marks", &S::max_marks, "at most this many marks per frame, best first")
        .range(1, 64);
    s.nested(&S::color, vision::mark_color_params);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }

  static const char* description() {
    return "shape recognition: Canny edges, Hough circles for discs, convex quadrilateral "
           "contours for squares (perspective trapezoids too), optional colour gate";
  }

  bool reports_outline() const override { return true; }
  std::vector<Detection> detect(const CameraFrame& frame, Image* accepted_mask) override {
    if (!core_) throw PluginError("hough_shape: detect() before configure()");
    try {
      return core_->detect(frame.image, accepted_mask);
    } catch (const std::invalid_argument& e) {
      throw PluginError(std::string("hough_shape: ") + e.what());
    }
  }

 protected:
  void on_configure(const ParamSet& p) override {
    try {
      core_.emplace(settings_schema().fill(p));
    } catch (const std::invalid_argument& e) {
      throw PluginError(std::string("hough_shape: ") + e.what());
    }
  }

 private:
  std::optional<HoughShapeCore> core_;
};

}  // namespace pawprint::hough_shape

using pawprint::hough_shape::HoughShapeDetector;
PAWPRINT_REGISTER_PLUGIN(pawprint::Detector, HoughShapeDetector, "hough_shape");
