// SPDX-License-Identifier: Apache-2.0
// Parameters declared once: SettingsSchema binds each parameter of a plugin to a field of its
// settings struct. It builds an ordinary ParamSchema (params.hpp), so validation, `pawprint
// schema` and the generated docs are the same as for a hand-written one; the defaults come from
// a default-constructed settings struct, and one fill() call reads a validated ParamSet into it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "pawprint/core/params.hpp"

namespace pawprint {

/// The spec a SettingsSchema adder declared, with ParamSpec's chainable setters and require().
/// Like ParamSpec&, use it in the adder's statement (the next adder may move the spec).
class BoundParam {
 public:
  explicit BoundParam(ParamSpec& spec) : spec_(&spec) {}
  BoundParam& range(std::optional<double> lo, std::optional<double> hi) {
    spec_->range(lo, hi);
    return *this;
  }
  BoundParam& size(int n) {
    spec_->size(n);
    return *this;
  }
  BoundParam& existing() {
    spec_->existing();
    return *this;
  }
  BoundParam& validate(std::function<void(const ConfigNode&)> fn) {
    spec_->validate(std::move(fn));
    return *this;
  }
  /// No default: the config must give it (the spec ParamSchema::required would declare).
  BoundParam& require() {
    spec_->required = true;
    spec_->default_value = std::monostate{};
    return *this;
  }
  ParamSpec& spec() const { return *spec_; }

 private:
  ParamSpec* spec_;
};

namespace detail {
[[noreturn]] inline void integer_out_of_field(const std::string& key, std::int64_t value,
                                              const std::string& lowest,
                                              const std::string& highest) {
  throw std::invalid_argument("parameter '" + key + "': " + std::to_string(value) +
                              " does not fit its setting (an integer in [" + lowest + ", " +
                              highest + "])");
}
[[noreturn]] inline void integer_default_too_large(const std::string& key) {
  throw std::logic_error("SettingsSchema: the default of '" + key +
                         "' does not fit an integer parameter");
}
[[noreturn]] inline void no_choice_for_default(const std::string& key) {
  throw std::logic_error("SettingsSchema: the default of '" + key + "' is none of its choices");
}
[[noreturn]] inline void not_a_choice(const std::string& key, const std::string& word) {
  throw std::logic_error("ParamSet: '" + word + "' is not a choice of parameter '" + key + "'");
}

/// `value` as an I; throws std::invalid_argument when I cannot hold it.
template <typename I>
I narrow_integer(std::int64_t value, const std::string& key) {
  using limits = std::numeric_limits<I>;
  bool fits = true;
  if constexpr (std::is_unsigned_v<I>) {
    fits = value >= 0;
    if constexpr (sizeof(I) < sizeof(std::int64_t))
      fits = fits && value <= static_cast<std::int64_t>(limits::max());
  } else if constexpr (sizeof(I) < sizeof(std::int64_t)) {
    fits = value >= static_cast<std::int64_t>(limits::min()) &&
           value <= static_cast<std::int64_t>(limits::max());
  }
  if (!fits) {
    integer_out_of_field(key, value, std::to_string(+limits::min()),
                         std::to_string(+limits::max()));
  }
  return static_cast<I>(value);
}

/// A field's default as the schema's std::int64_t (logic_error if it does not fit).
template <typename I>
std::int64_t integer_default(I value, const std::string& key) {
  if constexpr (std::is_unsigned_v<I> && sizeof(I) >= sizeof(std::int64_t)) {
    if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      integer_default_too_large(key);
  }
  return static_cast<std::int64_t>(value);
}
}  // namespace detail

/// Parameters declared once: binds each parameter to a field of a settings struct `S` (a plain
/// struct with default member initialisers). Every adder declares the parameter in an ordinary
/// ParamSchema (so validation, `pawprint schema` and the docs see no difference), with the
/// default taken from a default-constructed S, and remembers the field; fill() then reads a
/// validated ParamSet into an S in one call.
///
///   struct Settings {
///     double blur_sigma_px = 1.0;
///     int max_marks = 4;
///     EvidenceChannel channel = EvidenceChannel::redness;
///     vision::MarkColor color;
///   };
///   SettingsSchema<Settings> settings_schema() {
///     SettingsSchema<Settings> s;
///     s.choice("channel", &Settings::channel,
///              {{"redness", EvidenceChannel::redness}, {"luma", EvidenceChannel::luma}}, "...");
///     s.number("blur_sigma_px", &Settings::blur_sigma_px, "...").range(0.0, 2.0);
///     s.integer("max_marks", &Settings::max_marks, "...").range(1, 64);
///     s.nested(&Settings::color, vision::mark_color_params);
///     return s;
///   }
///   static ParamSchema schema() { return settings_schema().schema(); }
///   void on_configure(const ParamSet& p) override { settings_ = settings_schema().fill(p); }
///
/// The adders return a BoundParam, so range(), size(), existing(), validate() and require()
/// chain as with ParamSchema's ParamSpec. A key without a value in the set (an optional path left
/// unset) leaves its field at the struct's default.
template <typename S>
class SettingsSchema {
 public:
  /// Defaults from a default-constructed S.
  SettingsSchema() = default;
  /// Defaults from `defaults` (nested() passes the enclosing struct's member).
  explicit SettingsSchema(S defaults) : defaults_(std::move(defaults)) {}

  BoundParam boolean(std::string key, bool S::*field, std::string description) {
    ParamSpec& spec = schema_.boolean(key, defaults_.*field, std::move(description));
    bind(std::move(key),
         [field](const ParamSet& p, const std::string& k, S& s) { s.*field = p.get_bool(k); });
    return BoundParam(spec);
  }

  /// Any integral field (int, std::int64_t, std::uint8_t, ...). fill() throws
  /// std::invalid_argument (naming the key) for a value the field's type cannot hold, so
  /// declare a range() within it.
  template <typename I,
            std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool>, int> = 0>
  BoundParam integer(std::string key, I S::*field, std::string description) {
    const std::int64_t def = detail::integer_default(defaults_.*field, key);
    ParamSpec& spec = schema_.integer(key, def, std::move(description));
    bind(std::move(key), [field](const ParamSet& p, const std::string& k, S& s) {
      s.*field = detail::narrow_integer<I>(p.get_int(k), k);
    });
    return BoundParam(spec);
  }

  /// A double (or float) field.
  template <typename F, std::enable_if_t<std::is_floating_point_v<F>, int> = 0>
  BoundParam number(std::string key, F S::*field, std::string description) {
    ParamSpec& spec =
        schema_.number(key, static_cast<double>(defaults_.*field), std::move(description));
    bind(std::move(key), [field](const ParamSet& p, const std::string& k, S& s) {
      s.*field = static_cast<F>(p.get_number(k));
    });
    return BoundParam(spec);
  }

  BoundParam string(std::string key, std::string S::*field, std::string description) {
    ParamSpec& spec = schema_.string(key, defaults_.*field, std::move(description));
    bind(std::move(key),
         [field](const ParamSet& p, const std::string& k, S& s) { s.*field = p.get_string(k); });
    return BoundParam(spec);
  }

  /// One of a fixed set of words, each mapped to a value of the field (an enum, usually). The
  /// words are declared in the given order; the default is the word of the struct's value.
  template <typename E>
  BoundParam choice(std::string key, E S::*field, std::vector<std::pair<std::string, E>> options,
                    std::string description) {
    std::vector<std::string> words;
    const std::string* def = nullptr;
    for (const auto& [word, value] : options) {
      words.push_back(word);
      if (def == nullptr && value == defaults_.*field) def = &word;
    }
    if (def == nullptr) detail::no_choice_for_default(key);
    std::string def_word = *def;
    ParamSpec& spec =
        schema_.choice(key, std::move(words), std::move(def_word), std::move(description));
    bind(std::move(key),
         [field, options = std::move(options)](const ParamSet& p, const std::string& k, S& s) {
           const std::string& word = p.get_string(k);
           for (const auto& [w, value] : options) {
             if (w == word) {
               s.*field = value;
               return;
             }
           }
           detail::not_a_choice(k, word);
         });
    return BoundParam(spec);
  }

  BoundParam numbers(std::string key, std::vector<double> S::*field, std::string description) {
    ParamSpec& spec = schema_.numbers(key, defaults_.*field, std::move(description));
    bind(std::move(key),
         [field](const ParamSet& p, const std::string& k, S& s) { s.*field = p.get_numbers(k); });
    return BoundParam(spec);
  }

  BoundParam strings(std::string key, std::vector<std::string> S::*field, std::string description) {
    ParamSpec& spec = schema_.strings(key, defaults_.*field, std::move(description));
    bind(std::move(key),
         [field](const ParamSet& p, const std::string& k, S& s) { s.*field = p.get_strings(k); });
    return BoundParam(spec);
  }

  /// A path field; an empty default path means "not set".
  BoundParam path(std::string key, std::filesystem::path S::*field, std::string description) {
    ParamSpec& spec = schema_.path(key, (defaults_.*field).string(), std::move(description));
    bind(std::move(key),
         [field](const ParamSet& p, const std::string& k, S& s) { s.*field = p.get_path(k); });
    return BoundParam(spec);
  }
  /// A path field that tells "not set" (nullopt) from any value given, even an empty one.
  BoundParam path(std::string key, std::optional<std::filesystem::path> S::*field,
                  std::string description) {
    const auto& def = defaults_.*field;
    ParamSpec& spec =
        schema_.path(key, def ? def->string() : std::string(), std::move(description));
    bind(std::move(key),
         [field](const ParamSet& p, const std::string& k, S& s) { s.*field = p.get_path(k); });
    return BoundParam(spec);
  }

  /// The parameters of a member struct, declared by `declare(SettingsSchema<Sub>&)` (a helper
  /// shared by several plugins, e.g. vision::mark_color_params), here in this order, with the
  /// defaults of S's member.
  template <typename Sub, typename Declare>
  void nested(Sub S::*member, Declare&& declare) {
    SettingsSchema<Sub> sub(defaults_.*member);
    declare(sub);
    // The member's specs, in its order (ParamSchema::node checks the key is new; the copy then
    // replaces the whole spec).
    for (const ParamSpec& spec : sub.schema().specs())
      schema_.node(spec.key, spec.description) = spec;
    fillers_.push_back(
        [member, sub = std::move(sub)](const ParamSet& p, S& s) { sub.read(p, s.*member); });
  }

  /// A check on the filled struct beyond ranges (e.g. two parameters' order); it throws (a
  /// PluginError, or std::invalid_argument for a helper shared by plugins). fill() runs the
  /// checks, in order, after every field is set.
  void check(std::function<void(const S&)> fn) { checks_.push_back(std::move(fn)); }

  const ParamSchema& schema() const { return schema_; }
  const S& defaults() const { return defaults_; }

  /// The settings from validated parameters: the defaults, with every bound field that has a
  /// value in `params` set from it; then the checks.
  S fill(const ParamSet& params) const {
    S s = defaults_;
    read(params, s);
    return s;
  }
  /// The same into an existing struct.
  void read(const ParamSet& params, S& s) const {
    for (const auto& f : fillers_) f(params, s);
    for (const auto& c : checks_) c(s);
  }

 private:
  template <typename Set>
  void bind(const std::string& key, Set set) {
    fillers_.push_back([key, set = std::move(set)](const ParamSet& p, S& s) {
      if (p.has(key)) set(p, key, s);
    });
  }

  S defaults_{};
  ParamSchema schema_;
  std::vector<std::function<void(const ParamSet&, S&)>> fillers_;
  std::vector<std::function<void(const S&)>> checks_;
};

}  // namespace pawprint
