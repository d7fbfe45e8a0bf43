// SPDX-License-Identifier: Apache-2.0
// The plugin registry. A built-in plugin registers itself in exactly one place, its own .cpp:
//
//   PAWPRINT_REGISTER_PLUGIN(pawprint::Detector, ColorMaskDetector, "color_mask");
//
// The class must derive from the stage interface and provide
//   static pawprint::ParamSchema schema();   static const char* description();
// and a skill also
//   static pawprint::SkillPorts ports();     (the blackboard keys it reads and writes)
// Built-in plugins are compiled into OBJECT libraries (cmake/PawprintPlugin.cmake) so the linker
// cannot drop the registration. External plugins are shared libraries that use the same macro
// plus PAWPRINT_PLUGIN_LIBRARY() once (see plugin_library.hpp).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "pawprint/core/behavior.hpp"
#include "pawprint/core/detector.hpp"
#include "pawprint/core/floor_mapper.hpp"
#include "pawprint/core/leg_solver.hpp"
#include "pawprint/core/params.hpp"
#include "pawprint/core/plugin.hpp"
#include "pawprint/core/robot_backend.hpp"
#include "pawprint/core/skill.hpp"

namespace pawprint {

/// Bumped whenever a change to a public header breaks plugins built against the old one.
inline constexpr int kPluginApiVersion = 3;  // 2: typed blackboard keys, skill ports;
                                             // 3: FloorMapper::fixed_head_poses

struct PluginInfo {
  std::string stage;        ///< "detection", "mapping", "reach", "behavior", "backend", ...
  std::string name;         ///< short stable snake_case name used in YAML
  std::string description;  ///< one line
  std::string source;       ///< the .cpp that registered it, or "LIBRARY.so (FILE.cpp)"
  std::function<ParamSchema()> schema;
  std::function<std::unique_ptr<Plugin>()> create;
  /// Skills: the blackboard keys it reads and writes (its static ports()); empty otherwise.
  std::function<SkillPorts()> ports = [] { return SkillPorts(); };
};

class Registry {
 public:
  /// The process-wide registry (a function-local static: safe during static initialisation).
  static Registry& instance();

  /// The stages in pipeline order.
  static const std::vector<std::string>& stages();

  /// Adds a plugin. A bad name or a duplicate is recorded in problems() (registration runs
  /// during static initialisation, where throwing would abort the program).
  void add(PluginInfo info);
  /// Registration problems (duplicates naming both sources, bad names); empty when all is well.
  const std::vector<std::string>& problems() const { return problems_; }
  /// Throws PluginLoadError listing problems(), if there are any. Called at start-up.
  void check() const;

  const PluginInfo* find(std::string_view stage, std::string_view name) const;
  /// All plugins of `stage` ("" for every stage), sorted by stage order then name.
  std::vector<const PluginInfo*> list(std::string_view stage = {}) const;
  std::vector<std::string> names(std::string_view stage) const;
  /// Every stage that has `name` (names are unique per stage, not across stages).
  std::vector<const PluginInfo*> find_any_stage(std::string_view name) const;
  /// The error for a name `stage` does not have: "no skill plugin named 'x' (did you mean 'y'?);
  /// registered: a, b" plus the stages that do have it.
  std::string unknown_name_message(std::string_view stage, std::string_view name) const;

  /// Creates a plugin of the given interface by name, or null if there is none.
  template <typename Interface>
  std::unique_ptr<Interface> create(std::string_view name) const {
    const PluginInfo* info = find(Interface::kStage, name);
    if (info == nullptr) return nullptr;
    std::unique_ptr<Plugin> plugin = info->create();
    return std::unique_ptr<Interface>(static_cast<Interface*>(plugin.release()));
  }

  /// Used by the external-library loader: while staging, add() collects into a side list that
  /// is committed (with duplicate checks) only if the library's API version matches.
  void begin_staging();
  std::vector<PluginInfo> end_staging();
  /// Adds staged plugins; throws PluginLoadError on a duplicate, naming both sources, and then
  /// adds none of them.
  void commit(std::vector<PluginInfo> infos);

  /// Test hook: removes a plugin (for registry tests only).
  void remove_for_test(std::string_view stage, std::string_view name);

 private:
  Registry() = default;
  std::vector<PluginInfo> plugins_;
  std::vector<std::string> problems_;
  bool staging_ = false;
  std::vector<PluginInfo> staged_;
};

namespace detail {
template <typename T, typename = void>
struct has_schema : std::false_type {};
template <typename T>
struct has_schema<T, std::void_t<decltype(T::schema())>>
    : std::is_same<decltype(T::schema()), ParamSchema> {};
template <typename T, typename = void>
struct has_description : std::false_type {};
template <typename T>
struct has_description<T, std::void_t<decltype(T::description())>>
    : std::is_convertible<decltype(T::description()), std::string> {};
template <typename T, typename = void>
struct has_ports : std::false_type {};
template <typename T>
struct has_ports<T, std::void_t<decltype(T::ports())>>
    : std::is_same<decltype(T::ports()), SkillPorts> {};
/// A skill's static ports(); none for the other stages.
template <typename Impl>
std::function<SkillPorts()> ports_function() {
  if constexpr (std::is_base_of_v<Skill, Impl>) {
    static_assert(has_ports<Impl>::value,
                  "PAWPRINT_REGISTER_PLUGIN: a skill needs `static pawprint::SkillPorts ports();` "
                  "(the blackboard keys it reads and writes; `return {};` for none)");
    return &Impl::ports;
  } else {
    return [] { return SkillPorts(); };
  }
}
}  // namespace detail

template <typename Interface, typename Impl>
bool register_plugin(const char* name, const char* file) {
  static_assert(std::is_base_of_v<Interface, Impl>,
                "PAWPRINT_REGISTER_PLUGIN: the class must derive from the stage interface named "
                "first (Detector, FloorMapper, LegSolver, Behavior, RobotBackend, Skill)");
  static_assert(std::is_default_constructible_v<Impl>,
                "PAWPRINT_REGISTER_PLUGIN: the class needs a default constructor; take settings "
                "in on_configure(params)");
  static_assert(
      detail::has_schema<Impl>::value,
      "PAWPRINT_REGISTER_PLUGIN: the class needs `static pawprint::ParamSchema schema();`");
  static_assert(detail::has_description<Impl>::value,
                "PAWPRINT_REGISTER_PLUGIN: the class needs `static const char* description();`");
  Registry::instance().add(PluginInfo{
      Interface::kStage, name, Impl::description(), file, &Impl::schema,
      [] { return std::unique_ptr<Plugin>(new Impl()); }, detail::ports_function<Impl>()});
  return true;
}

}  // namespace pawprint

#define PAWPRINT_CONCAT_INNER(a, b) a##b
#define PAWPRINT_CONCAT(a, b) PAWPRINT_CONCAT_INNER(a, b)
/// Registers `Impl` (a subclass of `Interface`) under `name`. Use once, in the plugin's .cpp.
#define PAWPRINT_REGISTER_PLUGIN(Interface, Impl, name)                         \
  namespace {                                                                   \
  [[maybe_unused]] const bool PAWPRINT_CONCAT(pawprint_registered_, __LINE__) = \
      ::pawprint::register_plugin<Interface, Impl>(name, __FILE__);             \
  }                                                                             \
  static_assert(true, "")
