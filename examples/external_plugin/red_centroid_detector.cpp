// SPDX-License-Identifier: Apache-2.0
// An example external plugin: a detector that reports the centroid of all "clearly red" pixels.
// Build it as a shared library, then list it in a config:
//   plugins: { load: [path/to/libpawprint_example_plugin.so] }
//   pipeline: { detection: { plugin: red_centroid, params: { margin: 60 } } }
// It supports rgb8 frames only (and says so), to keep the example short.
#include <string>

#include "pawprint/core/errors.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/plugin_library.hpp"

namespace example {

// The parameters, with their defaults; settings_schema() binds each to its key.
struct RedCentroidSettings {
  int margin = 60;
  int min_pixels = 10;
};

class RedCentroid final : public pawprint::Detector {
 public:
  static pawprint::SettingsSchema<RedCentroidSettings> settings_schema() {
    pawprint::SettingsSchema<RedCentroidSettings> s;
    s.integer("margin", &RedCentroidSettings::margin, "how much R must exceed both G and B")
        .range(0, 255);
    s.integer("min_pixels", &RedCentroidSettings::min_pixels,
              "fewer accepted pixels than this is no mark")
        .range(1, 1 << 20);
    return s;
  }
  static pawprint::ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() { return "example: centroid of pixels with R > G,B + margin"; }

  std::vector<pawprint::Detection> detect(const pawprint::CameraFrame& frame,
                                          pawprint::Image* mask) override {
    const pawprint::Image& im = frame.image;
    if (im.format != pawprint::PixelFormat::rgb8) {
      throw pawprint::PluginError("red_centroid handles rgb8 frames only");
    }
    if (mask != nullptr)
      *mask = pawprint::Image::make(im.width, im.height, pawprint::PixelFormat::mono8);
    double su = 0.0, sv = 0.0;
    pawprint::Detection d;
    d.box = {im.width, im.height, -1, -1};
    for (int v = 0; v < im.height; ++v) {
      const std::uint8_t* p = im.row(v);
      for (int u = 0; u < im.width; ++u, p += 3) {
        if (p[0] < p[1] + settings_.margin || p[0] < p[2] + settings_.margin) continue;
        ++d.pixel_count;
        su += u;
        sv += v;
        d.box = {std::min(d.box.u_min, u), std::min(d.box.v_min, v), std::max(d.box.u_max, u),
                 std::max(d.box.v_max, v)};
        if (mask != nullptr) mask->row(v)[u] = 255;
      }
    }
    if (d.pixel_count < settings_.min_pixels) return {};
    d.centre_px = {su / d.pixel_count, sv / d.pixel_count};
    d.score = d.pixel_count;
    d.confidence = 1.0;
    return {d};
  }

 protected:
  void on_configure(const pawprint::ParamSet& p) override { settings_ = settings_schema().fill(p); }

 private:
  RedCentroidSettings settings_;
};

}  // namespace example

PAWPRINT_REGISTER_PLUGIN(pawprint::Detector, example::RedCentroid, "red_centroid");
PAWPRINT_PLUGIN_LIBRARY();
