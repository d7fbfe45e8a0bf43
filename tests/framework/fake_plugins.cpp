// SPDX-License-Identifier: Apache-2.0
#include "fake_plugins.hpp"

#include "pawprint/core/errors.hpp"
#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/settings_schema.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint::test {

std::atomic<int> live_backends{0};

CameraFrame synthetic_frame(std::uint64_t tick, bool mark_visible, double time_s) {
  CameraFrame frame;
  frame.image = Image::make(208, 160, PixelFormat::rgb8);
  for (auto& b : frame.image.data) b = 90;
  frame.timestamp_s = time_s;
  frame.sequence = tick;
  if (mark_visible) {
    const int u0 = 20 + static_cast<int>((tick * 7) % 160),
              v0 = 30 + static_cast<int>((tick * 3) % 110);
    for (int v = v0; v < v0 + 12; ++v) {
      for (int u = u0; u < u0 + 12; ++u) {
        std::uint8_t* p = frame.image.row(v) + 3 * u;
        p[0] = 220;
        p[1] = 30;
        p[2] = 30;
      }
    }
  }
  return frame;
}

namespace {

struct TestBackendSettings {
  std::uint64_t frame_every_ticks = 1;
  std::uint64_t mark_from_tick = 0;
  std::uint64_t mark_until_tick = 1000000;
  std::filesystem::path calibration_file;
};

// Joints follow commands instantly; a frame every `frame_every_ticks` ticks, with the mark
// visible on ticks in [mark_from_tick, mark_until_tick).
class TestBackend final : public RobotBackend {
 public:
  TestBackend() { ++live_backends; }
  ~TestBackend() override { --live_backends; }
  static SettingsSchema<TestBackendSettings> settings_schema() {
    using S = TestBackendSettings;
    SettingsSchema<S> s;
    s.integer("frame_every_ticks", &S::frame_every_ticks, "ticks between frames").range(1, 1000);
    s.integer("mark_from_tick", &S::mark_from_tick, "first tick with a visible mark").range(0, 1e9);
    s.integer("mark_until_tick", &S::mark_until_tick, "first tick without it again").range(0, 1e9);
    s.path("calibration_file", &S::calibration_file, "a relative path, to test path resolution");
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() { return "test double: kinematic joints, synthetic frames"; }

  SensorSnapshot read() override {
    SensorSnapshot s;
    s.time_s = time_s_;
    s.joint_rad = joints_;
    return s;
  }
  std::optional<CameraFrame> grab_frame() override {
    if (tick_ % settings_.frame_every_ticks != 0) return std::nullopt;
    const bool visible = tick_ >= settings_.mark_from_tick && tick_ < settings_.mark_until_tick;
    return synthetic_frame(tick_, visible, time_s_);
  }
  WriteReport write(const JointCommand& command) override {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (command.target_rad[i]) joints_[i] = *command.target_rad[i];
    }
    return {};
  }
  void advance_to(double t_s) override {
    time_s_ = t_s;
    ++tick_;
  }

 protected:
  void on_configure(const ParamSet& p) override { settings_ = settings_schema().fill(p); }

 private:
  JointVector joints_{};
  double time_s_ = 0.0;
  std::uint64_t tick_ = 0;
  TestBackendSettings settings_;
};

// Accepts clearly red pixels; one detection at their centroid.
class TestRedDetector final : public Detector {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: centroid of red pixels"; }
  std::vector<Detection> detect(const CameraFrame& frame, Image*) override {
    double su = 0, sv = 0;
    int n = 0;
    for (int v = 0; v < frame.image.height; ++v) {
      for (int u = 0; u < frame.image.width; ++u) {
        const std::uint8_t* p = frame.image.row(v) + 3 * u;
        if (p[0] > 150 && p[1] < 80 && p[2] < 80) {
          su += u;
          sv += v;
          ++n;
        }
      }
    }
    if (n == 0) return {};
    Detection d;
    d.centre_px = {su / n, sv / n};
    d.pixel_count = n;
    d.confidence = 1.0;
    return {d};
  }

 protected:
  void on_configure(const ParamSet&) override {}
};

// Maps pixel (u, v) to the floor point (u, v) millimetres, whatever the view: a floor seen
// straight down at 1 mm per pixel (for the floor check, whose answers are then plain geometry).
class TestFlatMapper final : public FloorMapper {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: pixel (u, v) is floor (u, v) mm"; }
  FloorPoint to_floor(const Eigen::Vector2d& pixel, const ViewGeometry&) const override {
    FloorPoint f;
    f.point_m = {pixel.x() / 1000.0, pixel.y() / 1000.0, 0.0};
    return f;
  }

 protected:
  void on_configure(const ParamSet&) override {}
};

class ThrowsInDetect final : public Detector {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: detect() throws"; }
  std::vector<Detection> detect(const CameraFrame&, Image*) override {
    throw PluginError("detector exploded on purpose");
  }

 protected:
  void on_configure(const ParamSet&) override {}
};

struct ScriptedBehaviorSettings {
  std::uint64_t succeed_after_ticks = 10;
};

// Commands head_pan = 0.01 * tick and succeeds after `succeed_after_ticks`.
class ScriptedBehavior final : public Behavior {
 public:
  static SettingsSchema<ScriptedBehaviorSettings> settings_schema() {
    SettingsSchema<ScriptedBehaviorSettings> s;
    s.integer("succeed_after_ticks", &ScriptedBehaviorSettings::succeed_after_ticks,
              "ticks until succeeded")
        .range(1, 1e9);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() { return "test double: scripted head pan"; }
  BehaviorStatus tick(TickContext& ctx) override {
    ctx.command.set(JointId::head_pan, 0.01 * static_cast<double>(ctx.tick), "script");
    return ctx.tick + 1 >= settings_.succeed_after_ticks ? BehaviorStatus::succeeded
                                                         : BehaviorStatus::running;
  }

 protected:
  void on_configure(const ParamSet& p) override { settings_ = settings_schema().fill(p); }

 private:
  ScriptedBehaviorSettings settings_;
};

class ThrowsInConfigure final : public Behavior {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: on_configure throws"; }
  BehaviorStatus tick(TickContext&) override { return BehaviorStatus::running; }

 protected:
  void on_configure(const ParamSet&) override { throw PluginError("cannot configure on purpose"); }
};

struct ThrowsInTickSettings {
  std::uint64_t throw_at_tick = 3;
};

class ThrowsInTick final : public Behavior {
 public:
  static SettingsSchema<ThrowsInTickSettings> settings_schema() {
    SettingsSchema<ThrowsInTickSettings> s;
    s.integer("throw_at_tick", &ThrowsInTickSettings::throw_at_tick, "tick that throws")
        .range(0, 1e9);
    return s;
  }
  static ParamSchema schema() { return settings_schema().schema(); }
  static const char* description() { return "test double: tick() throws"; }
  BehaviorStatus tick(TickContext& ctx) override {
    if (ctx.tick == settings_.throw_at_tick) throw std::runtime_error("tick exploded on purpose");
    return BehaviorStatus::running;
  }

 protected:
  void on_configure(const ParamSet& p) override { settings_ = settings_schema().fill(p); }

 private:
  ThrowsInTickSettings settings_;
};

// Two producers ("gait" and "reach") both command lf_j1 in one tick.
class ClaimsSameJoint final : public Behavior {
 public:
  static ParamSchema schema() { return {}; }
  static const char* description() { return "test double: two producers for one joint"; }
  BehaviorStatus tick(TickContext& ctx) override {
    ctx.command.set(JointId::lf_j1, 0.1, "gait");
    ctx.command.set(JointId::lf_j1, 0.2, "reach");
    return BehaviorStatus::running;
  }

 protected:
  void on_configure(const ParamSet&) override {}
};

}  // namespace
}  // namespace pawprint::test

PAWPRINT_REGISTER_PLUGIN(pawprint::RobotBackend, pawprint::test::TestBackend, "test_backend");
PAWPRINT_REGISTER_PLUGIN(pawprint::Detector, pawprint::test::TestRedDetector, "test_red");
PAWPRINT_REGISTER_PLUGIN(pawprint::Detector, pawprint::test::ThrowsInDetect, "throws_in_detect");
PAWPRINT_REGISTER_PLUGIN(pawprint::FloorMapper, pawprint::test::TestFlatMapper, "test_flat_mapper");
PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::test::ScriptedBehavior, "test_script");
PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::test::ThrowsInConfigure,
                         "throws_in_configure");
PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::test::ThrowsInTick, "throws_in_tick");
PAWPRINT_REGISTER_PLUGIN(pawprint::Behavior, pawprint::test::ClaimsSameJoint, "claims_same_joint");
