// SPDX-License-Identifier: Apache-2.0
#include "pawprint/core/blackboard.hpp"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>
#include <regex>

namespace pawprint {

std::string readable_type_name(const std::type_info& type) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> demangled(
      abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  std::string name = status == 0 && demangled ? demangled.get() : type.name();
  static const std::pair<std::string, std::string> kAliases[] = {
      {"std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >",
       "std::string"},
      {"Eigen::Matrix<double, 3, 1, 0, 3, 1>", "Eigen::Vector3d"},
      {"Eigen::Matrix<double, 2, 1, 0, 2, 1>", "Eigen::Vector2d"},
  };
  for (const auto& [from, to] : kAliases) {
    for (std::size_t pos = 0; (pos = name.find(from, pos)) != std::string::npos; pos += to.size()) {
      name.replace(pos, from.size(), to);
    }
  }
  // std::array<double, 18ul> → std::array<double, 18>
  static const std::regex kSize(R"(, (\d+)ul>)");
  return std::regex_replace(name, kSize, ", $1>");
}

std::vector<std::string> Blackboard::keys() const {
  std::vector<std::string> out;
  for (const auto& [name, e] : entries_) {
    if (e.value.has_value()) out.push_back(name);
  }
  return out;
}

std::string Blackboard::type_name(const std::string& name) const {
  const auto it = entries_.find(name);
  return it == entries_.end() ? std::string() : it->second.type_name;
}

void Blackboard::check_type(const Entry& e, const std::string& name, std::type_index type,
                            const std::string& type_name, const char* what) {
  if (e.type == type) return;
  const std::string held =
      e.value.has_value() ? "holds a " + e.type_name : "is a " + e.type_name + " (set earlier)";
  if (std::string(what) == "set") {
    throw PluginError("blackboard key '" + name + "' " + held + "; cannot set it to a " +
                      type_name + " (one key, one type)");
  }
  throw PluginError("blackboard key '" + name + "' " + held + ", not the " + type_name +
                    " asked for" + (std::string(what) == "erase" ? " (erase)" : ""));
}

void Blackboard::throw_missing(const std::string& name, const std::string& type_name) const {
  std::string present;
  for (const std::string& k : keys()) present += (present.empty() ? "" : ", ") + k;
  throw PluginError("blackboard has no key '" + name + "' (a " + type_name +
                    "; present: " + (present.empty() ? "none" : present) + ")");
}

const char* port_access_name(PortAccess access) {
  return access == PortAccess::read ? "read" : "write";
}

const SkillPort* SkillPorts::find(const std::string& key, PortAccess access) const {
  for (const SkillPort& p : ports_) {
    if (p.key == key && p.access == access) return &p;
  }
  return nullptr;
}

}  // namespace pawprint
