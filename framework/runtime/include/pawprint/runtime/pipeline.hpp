// SPDX-License-Identifier: Apache-2.0
// A Pipeline is one loaded configuration: the backend, the perception stages, the reach
// instances, the behaviour, the scheduler settings and the event bus they share.
// load_pipeline() is atomic: it validates the whole file first (reporting every error), then
// constructs and configures every plugin; on any failure it throws ConfigError and nothing of
// the new pipeline survives.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/clock.hpp"
#include "pawprint/core/events.hpp"
#include "pawprint/runtime/registry.hpp"

namespace pawprint {

struct SchedulerSettings {
  double period_s = 0.032;         ///< ERS-7 motion buffer: 4 frames × 8 ms
  bool realtime = false;           ///< true: sleep to the period; false: simulated clock
  int mark_lost_after_frames = 5;  ///< frames without a detection before mark_lost fires
  std::uint64_t max_ticks = 0;     ///< 0: no limit (pawprint run stops at this many ticks)
};

/// One configured stage instance (for listings and fault reports).
struct StageInstance {
  std::string stage;
  std::string instance;  ///< config path, e.g. "pipeline.reach.left_front"
  std::string plugin;
  Plugin* object = nullptr;
};

class Pipeline final : public StageAccess {
 public:
  explicit Pipeline(std::filesystem::path config_file);
  ~Pipeline() override;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  EventBus& events() { return events_; }
  const std::filesystem::path& config_file() const { return config_file_; }
  const SchedulerSettings& scheduler() const { return scheduler_; }

  RobotBackend* backend() const { return backend_.get(); }
  Behavior* behavior() const { return behavior_.get(); }
  Detector* detector() const override { return detector_.get(); }
  const FloorMapper* mapper() const override { return mapper_.get(); }
  const LegSolver* leg_solver(const std::string& instance) const override;
  std::vector<std::string> leg_solver_names() const override;
  /// Every instance in activation order (backend, detection, mapping, reach..., behaviour).
  std::vector<StageInstance> instances() const;
  std::shared_ptr<const RobotModel> robot() const { return robot_; }
  const MarkModel* mark_model() const override { return mark_ ? &*mark_ : nullptr; }
  /// The warnings of the load (e.g. an unreachable state in a behaviour definition); they are
  /// also logged when the pipeline is built.
  const std::vector<Diagnostic>& warnings() const { return warnings_; }

  /// Activates every plugin in stage order (deactivates again and rethrows if one fails).
  void activate();
  /// Deactivates in reverse order. Called by the destructor if still active.
  void deactivate();
  bool active() const { return active_; }

 private:
  friend std::unique_ptr<Pipeline> load_pipeline(const std::filesystem::path&, const Clock&);
  friend std::unique_ptr<Pipeline> load_pipeline_text(const std::string&, const std::string&,
                                                      const Clock&);
  static std::unique_ptr<Pipeline> build(const ConfigNode& root, const Clock& clock);

  // Declared first so that it is destroyed last: plugins may hold connections to it.
  EventBus events_;
  std::filesystem::path config_file_;
  SchedulerSettings scheduler_;
  std::shared_ptr<const RobotModel> robot_;
  std::optional<MarkModel> mark_;
  std::unique_ptr<RobotBackend> backend_;
  std::unique_ptr<Detector> detector_;
  std::unique_ptr<FloorMapper> mapper_;
  std::map<std::string, std::unique_ptr<LegSolver>> reach_;
  std::unique_ptr<Behavior> behavior_;
  std::vector<StageInstance> instances_;
  std::vector<Diagnostic> warnings_;
  bool active_ = false;
};

/// Validates a config without constructing any plugin (external plugin libraries it lists are
/// loaded, since their schemas are needed). Returns every diagnostic.
Diagnostics check_config(const std::filesystem::path& config_file);
Diagnostics check_config_text(const std::string& yaml, const std::string& file_label);

/// Loads, validates, constructs and configures (not yet activates) a pipeline. `clock` is given
/// to the plugins through their context and must outlive the pipeline.
/// Throws ConfigError with every diagnostic if anything is wrong.
std::unique_ptr<Pipeline> load_pipeline(const std::filesystem::path& config_file,
                                        const Clock& clock);
/// The same from YAML text; relative paths resolve against the current directory.
std::unique_ptr<Pipeline> load_pipeline_text(const std::string& yaml, const std::string& file_label,
                                             const Clock& clock);

}  // namespace pawprint
