// SPDX-License-Identifier: Apache-2.0
// ConfigNode: a YAML node that knows its file, position and key path, and reports problems into
// a shared Diagnostics. yaml-cpp's own errors carry no file and often no key or line, so every
// validator in Pawprint reads YAML through this class instead of calling as<T>() directly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pawprint/core/diagnostics.hpp"

namespace pawprint {

class ConfigNode {
 public:
  /// The root of a parsed file. `diagnostics` must outlive every ConfigNode made from it.
  ConfigNode(YAML::Node root, std::string file, Diagnostics& diagnostics);

  /// True if the key exists and is not null.
  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const YAML::Node& yaml() const { return node_; }
  Diagnostics& diagnostics() const { return *diagnostics_; }

  /// The value under `key` of a map. A missing key gives a node that is not present() and
  /// carries this node's position, so errors about it point at the enclosing map.
  ConfigNode operator[](const std::string& key) const;
  /// Element `i` of a sequence.
  ConfigNode at(std::size_t i) const;
  std::size_t size() const { return node_.size(); }
  /// The entries of a map in file order (key, value). Duplicate keys are reported as errors.
  std::vector<std::pair<std::string, ConfigNode>> entries() const;
  /// The elements of a sequence in order.
  std::vector<ConfigNode> elements() const;

  // Typed reads. On a wrong kind or a bad conversion they report an error at this node and
  // return nullopt. `what` describes the expectation for the message ("number in [0, 255]").
  std::optional<bool> as_bool() const;
  std::optional<std::int64_t> as_int() const;
  std::optional<double> as_number() const;
  std::optional<std::string> as_string() const;
  std::optional<std::vector<double>> as_numbers(int required_size = -1) const;
  std::optional<std::vector<std::string>> as_strings() const;

  /// Reports an error if this node is not a map; returns is_map().
  bool expect_map() const;
  /// Reports every key not in `allowed` as "unknown key" (with a suggestion). Returns true if none.
  bool check_keys(const std::vector<std::string>& allowed, std::string_view what = "key") const;
  /// Reports "missing required key 'key'" at this node if it is absent. Returns true if present.
  bool require(const std::string& key) const;

  void error(std::string message) const;
  void warning(std::string message) const;

  /// A path from the file: absolute paths are kept, relative ones resolve against the folder of
  /// the config file.
  std::filesystem::path resolve_path(const std::string& value) const;

  /// A node that is not part of any file (for programmatic configuration and defaults).
  static ConfigNode detached(YAML::Node node, std::string path, Diagnostics& diagnostics);

 private:
  ConfigNode(YAML::Node node, std::string path, std::shared_ptr<const std::string> file, int line,
             int column, Diagnostics* diagnostics);
  std::string child_path(const std::string& key) const;
  std::string scalar_text() const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
  int line_ = 0;
  int column_ = 0;
  Diagnostics* diagnostics_;
};

/// Parses a YAML file. Syntax errors and unreadable files are reported into `diagnostics` and
/// give nullopt.
std::optional<ConfigNode> load_yaml_file(const std::filesystem::path& file,
                                         Diagnostics& diagnostics);
/// Parses YAML text as if it came from `file_label` (tests, embedded defaults).
std::optional<ConfigNode> load_yaml_text(const std::string& text, const std::string& file_label,
                                         Diagnostics& diagnostics);

}  // namespace pawprint
