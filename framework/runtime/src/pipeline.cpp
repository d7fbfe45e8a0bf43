// SPDX-License-Identifier: Apache-2.0
// Loading a configuration: validate everything (collecting all diagnostics), then construct and
// configure every plugin into a new Pipeline; throw ConfigError and keep nothing on any failure.
#include "pawprint/runtime/pipeline.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "pawprint/core/errors.hpp"
#include "pawprint/kinematics/robot_model.hpp"
#include "pawprint/runtime/plugin_library.hpp"

namespace pawprint {
namespace {

const std::vector<std::string> kTopLevelKeys{"schema_version", "plugins",  "robot",    "backend",
                                             "scheduler",      "pipeline", "behavior", "mark"};

// One stage instance as written in the config, validated.
struct Declaration {
  std::string stage;
  std::string instance;    // config path
  std::string reach_name;  // for reach instances: the key under pipeline.reach
  const PluginInfo* info = nullptr;
  ParamSet params;
  std::string file;
  int line = 0;
  int column = 0;
};

struct Validated {
  SchedulerSettings scheduler;
  std::vector<Declaration> declarations;
  std::shared_ptr<const RobotModel> robot;
  std::optional<MarkModel> mark;
};

bool snake_case(const std::string& s) {
  if (s.empty() || s[0] < 'a' || s[0] > 'z') return false;
  for (char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

std::optional<Declaration> read_instance(const ConfigNode& node, const std::string& stage) {
  if (!node.expect_map()) return std::nullopt;
  node.check_keys({"plugin", "params"});
  if (!node.require("plugin")) return std::nullopt;
  const ConfigNode plugin_node = node["plugin"];
  auto name = plugin_node.as_string();
  if (!name) return std::nullopt;
  const Registry& registry = Registry::instance();
  const PluginInfo* info = registry.find(stage, *name);
  if (info == nullptr) {
    plugin_node.error(registry.unknown_name_message(stage, *name));
    return std::nullopt;
  }
  Declaration d;
  d.stage = stage;
  d.instance = node.path();
  d.info = info;
  d.params = validate_params(node["params"], info->schema(), stage + " plugin '" + *name + "'");
  d.file = node.file();
  d.line = node.line();
  d.column = node.column();
  return d;
}

void read_scheduler(const ConfigNode& node, SchedulerSettings& out) {
  if (!node.present() || !node.expect_map()) return;
  ParamSchema schema;
  schema.number("period_ms", 32.0, "tick period").range(1.0, 1000.0);
  schema.boolean("realtime", false, "sleep to the period (real robot) instead of simulated time");
  schema.integer("mark_lost_after_frames", 5, "frames without a detection before mark_lost")
      .range(1, 1000);
  schema.integer("max_ticks", 0, "stop after this many ticks (0: no limit)").range(0, 1e12);
  const ParamSet p = validate_params(node, schema, "the scheduler");
  out.period_s = p.get_number("period_ms") / 1000.0;
  out.realtime = p.get_bool("realtime");
  out.mark_lost_after_frames = static_cast<int>(p.get_int("mark_lost_after_frames"));
  out.max_ticks = static_cast<std::uint64_t>(p.get_int("max_ticks"));
}

// The `mark:` section (pawprint/core/mark_model.hpp).
std::optional<MarkModel> read_mark(const ConfigNode& node) {
  if (!node.present() || !node.expect_map()) return std::nullopt;
  const auto open_unit = [](const char* what) {
    return [what](const ConfigNode& n) {
      if (auto x = n.as_number(); x && (*x <= 0.0 || *x >= 1.0)) {
        n.error(fmt::format("{} must lie strictly between 0 and 1, got {}", what, *x));
      }
    };
  };
  ParamSchema schema;
  schema.choice("shape", {"square", "disc", "any"}, "square",
                "the mark's shape on the floor (any: judged by its area and elongation only)");
  schema.number("size_m", 0.04, "a square's side or a disc's diameter").range(0.005, 1.0);
  schema
      .number("size_tolerance", 0.25,
              "a detection seen whole is the mark if its size on the floor is within "
              "size_m x (1 +- this); strictly between 0 and 1")
      .range(0.0, 1.0)
      .validate(open_unit("size_tolerance"));
  schema
      .number("max_elongation", 1.15,
              "the most elongated floor outline that is the mark (1: a square or a disc), "
              "times 1 + one pixel's floor length / size_m")
      .range(1.0, 10.0);
  std::vector<std::string> colors;
  for (const auto& [name, hue] : mark_color_classes()) colors.push_back(name);
  colors.emplace_back("any");
  schema.choice("color", colors, "red",
                "the mark's colour class: a detection whose coloured pixels' median hue lies more "
                "than hue_tolerance_deg from the class's hue (HSV: red 0, orange 30, yellow 60, "
                "green 120, cyan 180, blue 240, magenta 300 degrees) is not the mark; any: no "
                "colour test");
  schema
      .number("hue_tolerance_deg", 10.0,
              "the farthest a mark's median hue lies from its class's hue, in degrees; above 0")
      .range(0.0, 90.0)
      .validate([](const ConfigNode& n) {
        if (auto x = n.as_number(); x && *x <= 0.0) {
          n.error(fmt::format("hue_tolerance_deg must be above 0, got {}", *x));
        }
      });
  schema
      .number("min_saturation", 0.25,
              "pixels of at least this HSV saturation (max - min) / max count towards a "
              "detection's hue (a grey floor, glare and the robot's shell have almost none)")
      .range(0.0, 0.95);
  const ParamSet p = validate_params(node, schema, "the mark model");
  MarkModel m;
  const std::string& shape = p.get_string("shape");
  m.shape = shape == "disc" ? MarkShape::disc : shape == "any" ? MarkShape::any : MarkShape::square;
  m.size_m = p.get_number("size_m");
  m.size_tolerance = p.get_number("size_tolerance");
  m.max_elongation = p.get_number("max_elongation");
  m.color = p.get_string("color");
  m.hue_tolerance_deg = p.get_number("hue_tolerance_deg");
  m.min_saturation = p.get_number("min_saturation");
  return m;
}

void load_libraries(const ConfigNode& node) {
  if (!node.present() || !node.expect_map()) return;
  node.check_keys({"load"});
  const ConfigNode load = node["load"];
  if (!load.present()) return;
  if (!load.is_sequence()) {
    load.error("expected a list of plugin library paths");
    return;
  }
  for (const ConfigNode& element : load.elements()) {
    auto value = element.as_string();
    if (!value) continue;
    try {
      load_plugin_library(element.resolve_path(*value));
    } catch (const PluginLoadError& e) {
      element.error(e.what());
    }
  }
}

Validated validate(const ConfigNode& root) {
  Validated v;
  Diagnostics& diagnostics = root.diagnostics();
  for (const auto& problem : Registry::instance().problems()) {
    diagnostics.add({Diagnostic::Severity::error, root.file(), 0, 0, "", problem});
  }
  if (!root.present()) {
    root.error("the file is empty; expected a map with keys " + join(kTopLevelKeys));
    return v;
  }
  if (!root.expect_map()) return v;
  root.entries();  // reports duplicate top-level keys
  root.check_keys(kTopLevelKeys);

  if (const ConfigNode version = root["schema_version"]; version.present()) {
    if (auto n = version.as_int(); n && *n != 1) {
      version.error("unsupported schema_version " + std::to_string(*n) + "; this pawprint reads 1");
    }
  }
  // Libraries first: their plugins must be registered before the stages are checked.
  load_libraries(root["plugins"]);

  if (const ConfigNode robot = root["robot"]; robot.present() && robot.expect_map()) {
    robot.check_keys({"description"});
    if (const ConfigNode description = robot["description"]; description.present()) {
      if (auto path = description.as_string()) {
        const auto resolved = description.resolve_path(*path);
        if (!std::filesystem::exists(resolved)) {
          description.error("no such file '" + resolved.string() + "'");
        } else {
          // Its own errors carry its own file name, line and column.
          v.robot = load_robot_model(resolved, diagnostics);
        }
      }
    }
  }
  read_scheduler(root["scheduler"], v.scheduler);
  v.mark = read_mark(root["mark"]);

  if (const ConfigNode backend = root["backend"]; backend.present()) {
    if (auto d = read_instance(backend, RobotBackend::kStage)) v.declarations.push_back(*d);
  }
  if (const ConfigNode pipeline = root["pipeline"]; pipeline.present() && pipeline.expect_map()) {
    pipeline.entries();
    pipeline.check_keys({"detection", "mapping", "reach"}, "stage");
    if (const ConfigNode n = pipeline["detection"]; n.present()) {
      if (auto d = read_instance(n, Detector::kStage)) v.declarations.push_back(*d);
    }
    if (const ConfigNode n = pipeline["mapping"]; n.present()) {
      if (auto d = read_instance(n, FloorMapper::kStage)) v.declarations.push_back(*d);
    }
    if (const ConfigNode reach = pipeline["reach"]; reach.present() && reach.expect_map()) {
      for (const auto& [name, node] : reach.entries()) {
        if (!snake_case(name)) {
          node.error("reach instance names must be snake_case ([a-z][a-z0-9_]*), e.g. left_front");
          continue;
        }
        if (auto d = read_instance(node, LegSolver::kStage)) {
          d->reach_name = name;
          v.declarations.push_back(*d);
        }
      }
    }
  }
  if (const ConfigNode behavior = root["behavior"]; behavior.present()) {
    if (auto d = read_instance(behavior, Behavior::kStage)) v.declarations.push_back(*d);
  }
  return v;
}

}  // namespace

// --- Pipeline ---------------------------------------------------------------------------------

Pipeline::Pipeline(std::filesystem::path config_file) : config_file_(std::move(config_file)) {}

Pipeline::~Pipeline() {
  try {
    deactivate();
  } catch (...) {  // a destructor must not throw; faults were reported when they happened
  }
}

const LegSolver* Pipeline::leg_solver(const std::string& instance) const {
  auto it = reach_.find(instance);
  return it == reach_.end() ? nullptr : it->second.get();
}

std::vector<std::string> Pipeline::leg_solver_names() const {
  std::vector<std::string> out;
  for (const auto& [name, solver] : reach_) out.push_back(name);
  return out;
}

std::vector<StageInstance> Pipeline::instances() const { return instances_; }

void Pipeline::activate() {
  if (active_) return;
  std::size_t done = 0;
  try {
    for (; done < instances_.size(); ++done) instances_[done].object->activate();
  } catch (...) {
    for (std::size_t i = done; i-- > 0;) instances_[i].object->deactivate();
    throw;
  }
  active_ = true;
}

void Pipeline::deactivate() {
  if (!active_) return;
  active_ = false;
  for (std::size_t i = instances_.size(); i-- > 0;) instances_[i].object->deactivate();
}

// --- loading ----------------------------------------------------------------------------------

std::unique_ptr<Pipeline> Pipeline::build(const ConfigNode& root, const Clock& clock) {
  Diagnostics& diagnostics = root.diagnostics();
  Validated v = validate(root);
  if (diagnostics.has_errors()) throw ConfigError(diagnostics);

  // Everything below happens on a pipeline nobody else can see yet; if any plugin fails to
  // configure, it is destroyed whole and the caller keeps what it had (atomic load).
  auto pipeline = std::unique_ptr<Pipeline>(new Pipeline(root.file()));
  pipeline->scheduler_ = v.scheduler;
  pipeline->robot_ = v.robot;
  pipeline->mark_ = v.mark;
  const std::filesystem::path config_dir = root.file().empty()
                                               ? std::filesystem::path()
                                               : std::filesystem::path(root.file()).parent_path();
  for (Declaration& d : v.declarations) {
    std::unique_ptr<Plugin> plugin = d.info->create();
    PluginContext context;
    context.instance = d.instance;
    context.plugin = d.info->name;
    context.events = &pipeline->events_;
    context.clock = &clock;
    context.config_dir = config_dir;
    context.robot = pipeline->robot_;
    try {
      plugin->configure(d.params, context);
    } catch (const ConfigError& e) {
      for (const auto& item : e.diagnostics().items()) diagnostics.add(item);
      continue;
    } catch (const std::exception& e) {
      diagnostics.add(
          {Diagnostic::Severity::error, d.file, d.line, d.column, d.instance,
           d.stage + " plugin '" + d.info->name + "' failed to configure: " + e.what()});
      continue;
    }
    Plugin* raw = plugin.get();
    if (d.stage == RobotBackend::kStage) {
      pipeline->backend_.reset(static_cast<RobotBackend*>(plugin.release()));
    } else if (d.stage == Detector::kStage) {
      pipeline->detector_.reset(static_cast<Detector*>(plugin.release()));
    } else if (d.stage == FloorMapper::kStage) {
      pipeline->mapper_.reset(static_cast<FloorMapper*>(plugin.release()));
    } else if (d.stage == LegSolver::kStage) {
      pipeline->reach_[d.reach_name].reset(static_cast<LegSolver*>(plugin.release()));
    } else if (d.stage == Behavior::kStage) {
      pipeline->behavior_.reset(static_cast<Behavior*>(plugin.release()));
    }
    pipeline->instances_.push_back({d.stage, d.instance, d.info->name, raw});
  }
  if (diagnostics.has_errors()) throw ConfigError(diagnostics);
  if (pipeline->mark_ && pipeline->detector_ && !pipeline->detector_->reports_outline()) {
    root["mark"].warning(
        "the detection plugin reports no outline: the floor check judges its detections by "
        "their size only, from their pixel counts (docs/detection.md, \"The floor check\")");
  }
  for (const Diagnostic& item : diagnostics.items()) {
    if (item.severity != Diagnostic::Severity::warning) continue;
    spdlog::warn("{}", item.to_string());
    pipeline->warnings_.push_back(item);
  }
  return pipeline;
}

Diagnostics check_config(const std::filesystem::path& config_file) {
  Diagnostics diagnostics;
  if (auto root = load_yaml_file(config_file, diagnostics)) validate(*root);
  return diagnostics;
}

Diagnostics check_config_text(const std::string& yaml, const std::string& file_label) {
  Diagnostics diagnostics;
  if (auto root = load_yaml_text(yaml, file_label, diagnostics)) validate(*root);
  return diagnostics;
}

std::unique_ptr<Pipeline> load_pipeline(const std::filesystem::path& config_file,
                                        const Clock& clock) {
  Diagnostics diagnostics;
  auto root = load_yaml_file(config_file, diagnostics);
  if (!root) throw ConfigError(diagnostics);
  return Pipeline::build(*root, clock);
}

std::unique_ptr<Pipeline> load_pipeline_text(const std::string& yaml, const std::string& file_label,
                                             const Clock& clock) {
  Diagnostics diagnostics;
  auto root = load_yaml_text(yaml, file_label, diagnostics);
  if (!root) throw ConfigError(diagnostics);
  return Pipeline::build(*root, clock);
}

}  // namespace pawprint
