// SPDX-License-Identifier: Apache-2.0
// One table per enum of its values' names, and the lookups both ways: the single way an enum is
// turned into the word users see (logs, JSON, YAML choices) and back.
//
//   inline constexpr EnumName<IkStatus> kIkStatusNames[] = {
//       {IkStatus::ok, "ok"}, {IkStatus::out_of_reach, "out_of_reach"}, ...};
//   enum_name(kIkStatusNames, IkStatus::ok)          → "ok"
//   enum_from_name(kIkStatusNames, "out_of_reach")   → IkStatus::out_of_reach
//   enum_names(kIkStatusNames)                       → {"ok", "out_of_reach", "joint_limit"}
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pawprint {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

/// The name of `value`; "?" for a value the table does not list (a cast integer).
template <typename E, std::size_t N>
constexpr std::string_view enum_name(const EnumName<E> (&table)[N], E value) {
  for (const EnumName<E>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

template <typename E, std::size_t N>
constexpr std::optional<E> enum_from_name(const EnumName<E> (&table)[N], std::string_view name) {
  for (const EnumName<E>& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

/// The names in table order (for a choice parameter's list of valid words).
template <typename E, std::size_t N>
std::vector<std::string> enum_names(const EnumName<E> (&table)[N]) {
  std::vector<std::string> names;
  for (const EnumName<E>& entry : table) names.emplace_back(entry.name);
  return names;
}

}  // namespace pawprint
