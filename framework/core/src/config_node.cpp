// SPDX-License-Identifier: Apache-2.0
#include "pawprint/core/config_node.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace pawprint {
namespace {

// yaml-cpp marks are 0-based and -1 for nodes without a position.
int one_based(int v) { return v >= 0 ? v + 1 : 0; }

std::string kind_name(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node root, std::string file, Diagnostics& diagnostics)
    : ConfigNode(root, "", std::make_shared<const std::string>(std::move(file)),
                 one_based(root.Mark().line), one_based(root.Mark().column), &diagnostics) {
  if (line_ == 0) line_ = 1;
  if (column_ == 0) column_ = 1;
}

ConfigNode::ConfigNode(YAML::Node node, std::string path, std::shared_ptr<const std::string> file,
                       int line, int column, Diagnostics* diagnostics)
    : node_(std::move(node)),
      path_(std::move(path)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      diagnostics_(diagnostics) {}

ConfigNode ConfigNode::detached(YAML::Node node, std::string path, Diagnostics& diagnostics) {
  return ConfigNode(std::move(node), std::move(path), std::make_shared<const std::string>(""), 0, 0,
                    &diagnostics);
}

std::string ConfigNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        YAML::Node value = it->second;
        const YAML::Mark m = value.Mark();
        int line = one_based(m.line), column = one_based(m.column);
        if (line == 0) {  // a null value has no mark of its own: use the key's
          line = one_based(it->first.Mark().line);
          column = one_based(it->first.Mark().column);
        }
        return ConfigNode(value, child_path(key), file_, line, column, diagnostics_);
      }
    }
  }
  return ConfigNode(YAML::Node(YAML::NodeType::Undefined), child_path(key), file_, line_, column_,
                    diagnostics_);
}

ConfigNode ConfigNode::at(std::size_t i) const {
  YAML::Node value = node_.IsSequence() && i < node_.size() ? node_[i] : YAML::Node();
  const YAML::Mark m = value.Mark();
  const int line = m.line >= 0 ? one_based(m.line) : line_;
  const int column = m.line >= 0 ? one_based(m.column) : column_;
  return ConfigNode(value, path_ + "[" + std::to_string(i) + "]", file_, line, column,
                    diagnostics_);
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  std::vector<std::pair<std::string, ConfigNode>> out;
  if (!node_.IsMap()) return out;
  std::map<std::string, int> first_line;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    const int key_line = one_based(it->first.Mark().line);
    const int key_column = one_based(it->first.Mark().column);
    if (auto found = first_line.find(key); found != first_line.end()) {
      diagnostics_->add(
          {Diagnostic::Severity::error, *file_, key_line, key_column, child_path(key),
           "duplicate key (first given on line " + std::to_string(found->second) + ")"});
      continue;
    }
    first_line[key] = key_line;
    YAML::Node value = it->second;
    int line = one_based(value.Mark().line), column = one_based(value.Mark().column);
    if (line == 0) {
      line = key_line;
      column = key_column;
    }
    out.emplace_back(key, ConfigNode(value, child_path(key), file_, line, column, diagnostics_));
  }
  return out;
}

std::vector<ConfigNode> ConfigNode::elements() const {
  std::vector<ConfigNode> out;
  if (!node_.IsSequence()) return out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i));
  return out;
}

void ConfigNode::error(std::string message) const {
  diagnostics_->add(
      {Diagnostic::Severity::error, *file_, line_, column_, path_, std::move(message)});
}

void ConfigNode::warning(std::string message) const {
  diagnostics_->add(
      {Diagnostic::Severity::warning, *file_, line_, column_, path_, std::move(message)});
}

std::string ConfigNode::scalar_text() const { return node_.IsScalar() ? node_.Scalar() : ""; }

std::optional<bool> ConfigNode::as_bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off") return false;
  }
  error("expected true or false, got " + kind_name(node_));
  return std::nullopt;
}

std::optional<std::int64_t> ConfigNode::as_int() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0) return v;
  }
  error("expected an integer, got " + kind_name(node_));
  return std::nullopt;
}

std::optional<double> ConfigNode::as_number() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0 && std::isfinite(v)) return v;
  }
  error("expected a number, got " + kind_name(node_));
  return std::nullopt;
}

std::optional<std::string> ConfigNode::as_string() const {
  if (node_.IsScalar()) return node_.Scalar();
  error("expected a string, got " + kind_name(node_));
  return std::nullopt;
}

std::optional<std::vector<double>> ConfigNode::as_numbers(int required_size) const {
  if (!node_.IsSequence()) {
    error("expected a list of numbers, got " + kind_name(node_));
    return std::nullopt;
  }
  if (required_size >= 0 && static_cast<int>(node_.size()) != required_size) {
    error("expected a list of " + std::to_string(required_size) + " numbers, got " +
          std::to_string(node_.size()));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (const auto& element : elements()) {
    auto v = element.as_number();
    if (v) out.push_back(*v);
    ok = ok && v.has_value();
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<std::string>> ConfigNode::as_strings() const {
  if (!node_.IsSequence()) {
    error("expected a list of strings, got " + kind_name(node_));
    return std::nullopt;
  }
  std::vector<std::string> out;
  bool ok = true;
  for (const auto& element : elements()) {
    auto v = element.as_string();
    if (v) out.push_back(*v);
    ok = ok && v.has_value();
  }
  if (!ok) return std::nullopt;
  return out;
}

bool ConfigNode::expect_map() const {
  if (node_.IsMap()) return true;
  error("expected a map (key: value entries), got " + kind_name(node_));
  return false;
}

bool ConfigNode::check_keys(const std::vector<std::string>& allowed, std::string_view what) const {
  if (!node_.IsMap()) return true;
  bool ok = true;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    ok = false;
    std::string message = "unknown " + std::string(what);
    const std::string suggestion = closest_match(key, allowed);
    if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
    message += "; known: " + (allowed.empty() ? std::string("none") : join(allowed));
    diagnostics_->add({Diagnostic::Severity::error, *file_, one_based(it->first.Mark().line),
                       one_based(it->first.Mark().column), child_path(key), message});
  }
  return ok;
}

bool ConfigNode::require(const std::string& key) const {
  if ((*this)[key].present()) return true;
  error("missing required key '" + key + "'");
  return false;
}

std::filesystem::path ConfigNode::resolve_path(const std::string& value) const {
  std::filesystem::path p(value);
  if (p.is_absolute() || file_->empty()) return p;
  return std::filesystem::path(*file_).parent_path() / p;
}

std::optional<ConfigNode> load_yaml_text(const std::string& text, const std::string& file_label,
                                         Diagnostics& diagnostics) {
  try {
    YAML::Node root = YAML::Load(text);
    return ConfigNode(root, file_label, diagnostics);
  } catch (const YAML::Exception& e) {
    diagnostics.add({Diagnostic::Severity::error, file_label, one_based(e.mark.line),
                     one_based(e.mark.column), "", "YAML syntax: " + e.msg});
    return std::nullopt;
  }
}

std::optional<ConfigNode> load_yaml_file(const std::filesystem::path& file,
                                         Diagnostics& diagnostics) {
  std::ifstream in(file);
  if (!in) {
    diagnostics.add({Diagnostic::Severity::error, file.string(), 0, 0, "",
                     std::filesystem::exists(file) ? "cannot read the file" : "no such file"});
    return std::nullopt;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return load_yaml_text(buffer.str(), file.string(), diagnostics);
}

}  // namespace pawprint
