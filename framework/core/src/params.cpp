// SPDX-License-Identifier: Apache-2.0
#include "pawprint/core/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "pawprint/core/enum_names.hpp"

namespace pawprint {
namespace {

std::string number_text(double v) {
  if (std::floor(v) == v && std::fabs(v) < 1e15)
    return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("{}", v);
}

bool in_range(const ParamSpec& spec, double v) {
  return (!spec.min || v >= *spec.min) && (!spec.max || v <= *spec.max);
}

std::string range_text(const ParamSpec& spec) {
  if (spec.min && spec.max)
    return "in [" + number_text(*spec.min) + ", " + number_text(*spec.max) + "]";
  if (spec.min) return ">= " + number_text(*spec.min);
  if (spec.max) return "<= " + number_text(*spec.max);
  return "";
}

constexpr EnumName<ParamType> kParamTypeNames[] = {{ParamType::boolean, "bool"},
                                                   {ParamType::integer, "integer"},
                                                   {ParamType::number, "number"},
                                                   {ParamType::string, "string"},
                                                   {ParamType::choice, "choice"},
                                                   {ParamType::number_list, "number list"},
                                                   {ParamType::string_list, "string list"},
                                                   {ParamType::path, "path"},
                                                   {ParamType::node, "map"}};

}  // namespace

std::string_view param_type_name(ParamType type) { return enum_name(kParamTypeNames, type); }

std::string ParamSpec::expectation() const {
  std::string r = range_text(*this);
  switch (type) {
    case ParamType::boolean:
      return "true or false";
    case ParamType::integer:
      return r.empty() ? "an integer" : "an integer " + r;
    case ParamType::number:
      return r.empty() ? "a number" : "a number " + r;
    case ParamType::string:
      return "a string";
    case ParamType::choice:
      return "one of " + join(choices);
    case ParamType::number_list: {
      std::string s = list_size >= 0 ? "a list of " + std::to_string(list_size) + " numbers"
                                     : "a list of numbers";
      return r.empty() ? s : s + ", each " + r;
    }
    case ParamType::string_list:
      return "a list of strings";
    case ParamType::path:
      return must_exist ? "a path to an existing file" : "a path";
    case ParamType::node:
      return "a map";
  }
  return "";
}

std::string ParamSpec::default_text() const {
  if (required) return "required";
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return "(none)";
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, double>) {
          return number_text(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return v.empty() ? "\"\"" : v;
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::vector<std::string> parts;
          for (double d : v) parts.push_back(number_text(d));
          return "[" + join(parts) + "]";
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          return "[" + join(v) + "]";
        } else {
          return "(map)";
        }
      },
      default_value);
}

static ParamSpec make_spec(std::string key, ParamType type, std::string description, bool required,
                           ParamValue def) {
  ParamSpec spec;
  spec.key = std::move(key);
  spec.type = type;
  spec.description = std::move(description);
  spec.required = required;
  spec.default_value = std::move(def);
  return spec;
}

ParamSpec& ParamSchema::add(ParamSpec spec) {
  for (const auto& s : specs_) {
    if (s.key == spec.key)
      throw std::logic_error("ParamSchema: key '" + spec.key + "' declared twice");
  }
  specs_.push_back(std::move(spec));
  return specs_.back();
}

ParamSpec& ParamSchema::boolean(std::string key, bool def, std::string description) {
  return add(make_spec(std::move(key), ParamType::boolean, std::move(description), false, def));
}
ParamSpec& ParamSchema::integer(std::string key, std::int64_t def, std::string description) {
  return add(make_spec(std::move(key), ParamType::integer, std::move(description), false, def));
}
ParamSpec& ParamSchema::number(std::string key, double def, std::string description) {
  return add(make_spec(std::move(key), ParamType::number, std::move(description), false, def));
}
ParamSpec& ParamSchema::string(std::string key, std::string def, std::string description) {
  return add(
      make_spec(std::move(key), ParamType::string, std::move(description), false, std::move(def)));
}
ParamSpec& ParamSchema::choice(std::string key, std::vector<std::string> choices, std::string def,
                               std::string description) {
  ParamSpec& spec = add(
      make_spec(std::move(key), ParamType::choice, std::move(description), false, std::move(def)));
  spec.choices = std::move(choices);
  return spec;
}
ParamSpec& ParamSchema::numbers(std::string key, std::vector<double> def, std::string description) {
  return add(make_spec(std::move(key), ParamType::number_list, std::move(description), false,
                       std::move(def)));
}
ParamSpec& ParamSchema::strings(std::string key, std::vector<std::string> def,
                                std::string description) {
  return add(make_spec(std::move(key), ParamType::string_list, std::move(description), false,
                       std::move(def)));
}
ParamSpec& ParamSchema::path(std::string key, std::string def, std::string description) {
  ParamValue value;
  if (!def.empty()) value = std::move(def);
  return add(make_spec(std::move(key), ParamType::path, std::move(description), false, value));
}
ParamSpec& ParamSchema::node(std::string key, std::string description) {
  return add(make_spec(std::move(key), ParamType::node, std::move(description), false, {}));
}
ParamSpec& ParamSchema::required(std::string key, ParamType type, std::string description) {
  return add(make_spec(std::move(key), type, std::move(description), true, {}));
}

const ParamSpec* ParamSchema::find(const std::string& key) const {
  for (const auto& s : specs_) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

std::vector<std::string> ParamSchema::keys() const {
  std::vector<std::string> out;
  for (const auto& s : specs_) out.push_back(s.key);
  return out;
}

// --- ParamSet ---------------------------------------------------------------------------------

bool ParamSet::has(const std::string& key) const {
  auto it = values_.find(key);
  return it != values_.end() && !std::holds_alternative<std::monostate>(it->second);
}

bool ParamSet::given(const std::string& key) const {
  auto it = given_.find(key);
  return it != given_.end() && it->second;
}

void ParamSet::set(const std::string& key, ParamValue value, bool given) {
  values_[key] = std::move(value);
  given_[key] = given;
}

const ParamValue& ParamSet::value(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("ParamSet: no parameter '" + key + "'");
  return it->second;
}

template <typename T>
static const T& typed(const ParamValue& v, const std::string& key, const char* type) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("ParamSet: parameter '" + key + "' is not a " + type);
}

bool ParamSet::get_bool(const std::string& key) const {
  return typed<bool>(value(key), key, "bool");
}
std::int64_t ParamSet::get_int(const std::string& key) const {
  return typed<std::int64_t>(value(key), key, "integer");
}
double ParamSet::get_number(const std::string& key) const {
  const ParamValue& v = value(key);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return typed<double>(v, key, "number");
}
const std::string& ParamSet::get_string(const std::string& key) const {
  return typed<std::string>(value(key), key, "string");
}
const std::vector<double>& ParamSet::get_numbers(const std::string& key) const {
  return typed<std::vector<double>>(value(key), key, "number list");
}
const std::vector<std::string>& ParamSet::get_strings(const std::string& key) const {
  return typed<std::vector<std::string>>(value(key), key, "string list");
}
std::filesystem::path ParamSet::get_path(const std::string& key) const {
  return typed<std::string>(value(key), key, "path");
}
const YAML::Node& ParamSet::get_node(const std::string& key) const {
  return typed<YAML::Node>(value(key), key, "map");
}

YAML::Node ParamSet::to_yaml() const {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& [key, v] : values_) {
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (!std::is_same_v<T, std::monostate>) out[key] = x;
        },
        v);
  }
  return out;
}

// --- validation -------------------------------------------------------------------------------

namespace {

// Reads one value of `spec` from `node`, reporting errors; nullopt when bad.
std::optional<ParamValue> read_value(const ConfigNode& node, const ParamSpec& spec) {
  auto range_error = [&](double v) {
    node.error("expected " + spec.expectation() + ", got " + number_text(v));
  };
  switch (spec.type) {
    case ParamType::boolean:
      if (auto v = node.as_bool()) return ParamValue(*v);
      return std::nullopt;
    case ParamType::integer: {
      const auto parsed = node.as_int();
      if (!parsed) return std::nullopt;
      const std::int64_t v = *parsed;
      if (!in_range(spec, static_cast<double>(v))) {
        range_error(static_cast<double>(v));
        return std::nullopt;
      }
      return ParamValue(v);
    }
    case ParamType::number: {
      auto v = node.as_number();
      if (!v) return std::nullopt;
      if (!in_range(spec, *v)) {
        range_error(*v);
        return std::nullopt;
      }
      return ParamValue(*v);
    }
    case ParamType::string: {
      if (auto v = node.as_string()) return ParamValue(*v);
      return std::nullopt;
    }
    case ParamType::choice: {
      auto v = node.as_string();
      if (!v) return std::nullopt;
      if (std::find(spec.choices.begin(), spec.choices.end(), *v) == spec.choices.end()) {
        std::string message = "'" + *v + "' is not one of " + join(spec.choices);
        const std::string suggestion = closest_match(*v, spec.choices);
        if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
        node.error(message);
        return std::nullopt;
      }
      return ParamValue(*v);
    }
    case ParamType::number_list: {
      auto v = node.as_numbers(spec.list_size);
      if (!v) return std::nullopt;
      for (std::size_t i = 0; i < v->size(); ++i) {
        if (!in_range(spec, (*v)[i])) {
          node.at(i).error("expected each element " + range_text(spec) + ", got " +
                           number_text((*v)[i]));
          return std::nullopt;
        }
      }
      return ParamValue(*v);
    }
    case ParamType::string_list: {
      if (auto v = node.as_strings()) return ParamValue(*v);
      return std::nullopt;
    }
    case ParamType::path: {
      auto v = node.as_string();
      if (!v) return std::nullopt;
      const std::filesystem::path resolved = node.resolve_path(*v);
      if (spec.must_exist && !std::filesystem::exists(resolved)) {
        node.error("no such file '" + resolved.string() + "'");
        return std::nullopt;
      }
      return ParamValue(resolved.string());
    }
    case ParamType::node:
      if (!node.expect_map()) return std::nullopt;
      return ParamValue(node.yaml());
  }
  return std::nullopt;
}

}  // namespace

ParamSet validate_params(const ConfigNode& params, const ParamSchema& schema,
                         const std::string& owner) {
  ParamSet out;
  const bool present = params.present();
  if (present && !params.expect_map()) {
    for (const auto& spec : schema.specs()) out.set(spec.key, spec.default_value, false);
    return out;
  }
  if (present) params.check_keys(schema.keys(), "parameter for " + owner);
  for (const auto& spec : schema.specs()) {
    const ConfigNode node = params[spec.key];
    if (!node.present()) {
      if (spec.required) {
        params.error("missing required parameter '" + spec.key + "' (" + spec.expectation() + ": " +
                     spec.description + ")");
      }
      out.set(spec.key, spec.default_value, false);
      continue;
    }
    const std::size_t errors_before = params.diagnostics().error_count();
    std::optional<ParamValue> value = read_value(node, spec);
    if (value && spec.validator) spec.validator(node);
    if (value && params.diagnostics().error_count() == errors_before) {
      out.set(spec.key, std::move(*value), true);
    } else {
      out.set(spec.key, spec.default_value, false);
    }
  }
  return out;
}

ParamSet default_params(const ParamSchema& schema) {
  ParamSet out;
  for (const auto& spec : schema.specs()) {
    if (spec.required) {
      throw std::logic_error("default_params: parameter '" + spec.key + "' is required");
    }
    out.set(spec.key, spec.default_value, false);
  }
  return out;
}

}  // namespace pawprint
