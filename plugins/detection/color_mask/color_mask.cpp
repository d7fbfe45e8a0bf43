// SPDX-License-Identifier: Apache-2.0
// The `color_mask` detection plugin: the origin report's "virtual mask" (see color_mask_core.hpp,
// README.md).
#include <optional>
#include <stdexcept>

#include "pawprint/color_mask/color_mask_core.hpp"
#include "pawprint/core/errors.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::color_mask {

class ColorMaskDetector final : public Detector {
 public:
  static SettingsSchema<ColorMaskSettings> settings_schema() {
    using S = ColorMaskSettings;
    SettingsSchema<S> s;
    s.integer("window_px", &S::window_px,
              "side k of the square window slid over the frame (odd); the mark is where the "
              "window holds the most accepted pixels")
        .range(1, 63)
        .validate([](const ConfigNode& node) {
          const auto k = node.as_int();
          if (k && *k % 2 == 0)
            node.error("window_px must be odd (the window is centred on a pixel)");
        });
    s.number("min_window_fill", &S::min_window_fill,
             "minimum fraction of the k×k window's pixels that must be accepted for a mark")
        .range(0.0, 1.0);
    s.integer("min_area_px", &S::min_pixel_count, "smallest mark region kept, in accepted pixels")
        .range(1, 1 << 24);
    s.integer("max_marks", &S::max_marks, "at most this many marks per frame, best first")
        .range(1, 64);
    s.nested(&S::color, vision::mark_color_params);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }

  static const char* description() {
    return "colour mask: the k×k window with the most mark-coloured pixels (RGB or ERS-7 YCbCr), "
           "centroid of its region";
  }

  bool reports_outline() const override { return true; }
  std::vector<Detection> detect(const CameraFrame& frame, Image* accepted_mask) override {
    if (!core_) throw PluginError("color_mask: detect() before configure()");
    try {
      return core_->detect(frame.image, accepted_mask);
    } catch (const std::invalid_argument& e) {
      throw PluginError(std::string("color_mask: ") + e.what());
    }
  }

 protected:
  void on_configure(const ParamSet& params) override {
    try {
      core_.emplace(settings_schema().fill(params));
    } catch (const std::invalid_argument& e) {
      throw PluginError(std::string("color_mask: ") + e.what());
    }
  }

 private:
  std::optional<ColorMaskCore> core_;
};

}  // namespace pawprint::color_mask

using pawprint::color_mask::ColorMaskDetector;
PAWPRINT_REGISTER_PLUGIN(pawprint::Detector, ColorMaskDetector, "color_mask");
