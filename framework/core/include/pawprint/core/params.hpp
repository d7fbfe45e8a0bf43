// SPDX-License-Identifier: Apache-2.0
// Typed plugin parameters: a plugin declares a ParamSchema; the loader validates the YAML
// `params:` map against it (all errors at once, before any plugin is constructed) and hands the
// plugin a ParamSet whose getters cannot fail for declared keys.
// Key names carry their unit as a suffix when they have one (_m, _rad, _deg, _ms, _px).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pawprint/core/config_node.hpp"

namespace pawprint {

enum class ParamType {
  boolean,
  integer,
  number,  ///< double
  string,
  choice,       ///< one string of a fixed set
  number_list,  ///< list of doubles, optionally of fixed length
  string_list,
  path,  ///< a file path; relative to the config file's folder
  node,  ///< free-form YAML checked by the spec's own validator (e.g. state machines)
};
std::string_view param_type_name(ParamType type);

using ParamValue = std::variant<std::monostate, bool, std::int64_t, double, std::string,
                                std::vector<double>, std::vector<std::string>, YAML::Node>;

/// One declared parameter. Built with ParamSchema's adders and the chainable setters below.
struct ParamSpec {
  std::string key;
  ParamType type = ParamType::number;
  std::string description;
  bool required = false;
  ParamValue default_value;   ///< monostate when required (or an optional path/node)
  std::optional<double> min;  ///< inclusive bound for integer, number and each list element
  std::optional<double> max;
  std::vector<std::string> choices;  ///< for choice
  int list_size = -1;                ///< for number_list: required length, -1 for any
  bool must_exist = false;           ///< for path: the file must exist at load time
  /// For node (optional for others): extra checks; report problems through the node.
  std::function<void(const ConfigNode&)> validator;

  ParamSpec& range(std::optional<double> lo, std::optional<double> hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParamSpec& size(int n) {
    list_size = n;
    return *this;
  }
  ParamSpec& existing() {
    must_exist = true;
    return *this;
  }
  ParamSpec& validate(std::function<void(const ConfigNode&)> fn) {
    validator = std::move(fn);
    return *this;
  }
  /// "number in [0, 255]", "one of rgb, ycbcr", ... (used in messages and docs)
  std::string expectation() const;
  /// The default as YAML-ish text, or "required" / "(none)".
  std::string default_text() const;
};

class ParamSchema {
 public:
  ParamSpec& boolean(std::string key, bool def, std::string description);
  ParamSpec& integer(std::string key, std::int64_t def, std::string description);
  ParamSpec& number(std::string key, double def, std::string description);
  ParamSpec& string(std::string key, std::string def, std::string description);
  ParamSpec& choice(std::string key, std::vector<std::string> choices, std::string def,
                    std::string description);
  ParamSpec& numbers(std::string key, std::vector<double> def, std::string description);
  ParamSpec& strings(std::string key, std::vector<std::string> def, std::string description);
  /// A path parameter; `def` empty means "not set" (optional) unless made required().
  ParamSpec& path(std::string key, std::string def, std::string description);
  ParamSpec& node(std::string key, std::string description);
  /// A parameter with no default, of any type: the config must give it.
  ParamSpec& required(std::string key, ParamType type, std::string description);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& key) const;
  std::vector<std::string> keys() const;

 private:
  ParamSpec& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

/// Validated parameter values. Getters throw std::logic_error only on programmer errors (a key
/// the schema does not declare, or the wrong type), never because of user input.
class ParamSet {
 public:
  ParamSet() = default;
  bool has(const std::string& key) const;    ///< declared with a value (default or given)
  bool given(const std::string& key) const;  ///< written in the config file
  bool get_bool(const std::string& key) const;
  std::int64_t get_int(const std::string& key) const;
  double get_number(const std::string& key) const;              ///< also accepts integer values
  const std::string& get_string(const std::string& key) const;  ///< string and choice
  const std::vector<double>& get_numbers(const std::string& key) const;
  const std::vector<std::string>& get_strings(const std::string& key) const;
  std::filesystem::path get_path(const std::string& key) const;  ///< already resolved
  const YAML::Node& get_node(const std::string& key) const;

  void set(const std::string& key, ParamValue value, bool given);
  /// The values as a YAML map (for logs and for `pawprint schema` defaults).
  YAML::Node to_yaml() const;

 private:
  const ParamValue& value(const std::string& key) const;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, bool> given_;
};

/// Validates `params` (a map, or absent for "all defaults") against `schema`. Errors go to the
/// node's diagnostics; the returned set holds defaults where a value was missing or bad.
/// `owner` names the plugin in messages ("detection plugin 'color_mask'").
ParamSet validate_params(const ConfigNode& params, const ParamSchema& schema,
                         const std::string& owner);

/// The defaults of a schema, without a file (for tests and for `pawprint schema`).
/// Fails (logic_error) if the schema has required parameters.
ParamSet default_params(const ParamSchema& schema);

}  // namespace pawprint
