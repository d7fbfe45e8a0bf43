// SPDX-License-Identifier: Apache-2.0
// The blackboard of a behaviour: named values its skills share (the located mark, the chosen
// paw...), each reached only through a typed key:
//
//   inline const pawprint::Key<Eigen::Vector3d> kTarget{"mark.target_m"};
//   board.set(kTarget, target);                        // the type comes from the key
//   const Eigen::Vector3d& t = board.get(kTarget);     // PluginError naming the key if absent
//   if (const Eigen::Vector3d* p = board.find(kTarget)) ...
//
// One name has one type for the life of the board: a set, get, find, has or erase with a key of
// another type than the one the name was first set with is a PluginError that names both types
// readably ("Eigen::Vector3d", "pawprint::Leg"). What a skill reads and writes is declared with
// SkillPorts (its static ports(), shown by `pawprint schema` and checked when a state machine
// loads).
#pragma once

#include <any>
#include <map>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

#include "pawprint/core/errors.hpp"

namespace pawprint {

/// A readable name of a C++ type: the demangled typeid name, with std::string, Eigen::Vector2d,
/// Eigen::Vector3d and std::array<...> sizes spelled as in source ("std::array<double, 18>").
std::string readable_type_name(const std::type_info& type);

/// The name and type of one blackboard value. Define each once (e.g. in a `key` namespace next to
/// the skills that share it) and use the constant everywhere; there is no string-keyed access.
template <typename T>
class Key {
 public:
  using value_type = T;
  explicit Key(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }
  /// The value type's readable name (readable_type_name).
  static const std::string& type_name() {
    static const std::string name = readable_type_name(typeid(T));
    return name;
  }

 private:
  std::string name_;
};

namespace detail {
template <typename T>
struct same {
  using type = T;
};
}  // namespace detail

/// Named values shared by the skills of one behaviour. Reading a missing key, or a key of another
/// type, is a PluginError that names the key (and the keys present), so a miswired state machine
/// fails loudly instead of reaching for a default.
class Blackboard {
 public:
  /// Stores `value` under the key. Throws PluginError if the name already has another type (a
  /// value of it is present, or an earlier set gave it that type; erase and clear keep the type).
  template <typename T>
  void set(const Key<T>& key, typename detail::same<T>::type value) {
    Entry& e = entry_for<T>(key, "set");
    e.value = std::move(value);
  }
  /// Whether a value is present (throws PluginError if the name has another type).
  template <typename T>
  bool has(const Key<T>& key) const {
    return find(key) != nullptr;
  }
  /// Removes the value, if any (throws PluginError if the name has another type). The name keeps
  /// its type.
  template <typename T>
  void erase(const Key<T>& key) {
    const auto it = entries_.find(key.name());
    if (it == entries_.end()) return;
    check_type(it->second, key.name(), std::type_index(typeid(T)), Key<T>::type_name(), "erase");
    it->second.value.reset();
  }
  /// Removes every value; the names keep their types.
  void clear() {
    for (auto& [name, e] : entries_) e.value.reset();
  }
  /// The names that hold a value, sorted.
  std::vector<std::string> keys() const;
  /// The readable type of a name that was ever set ("" if none was).
  std::string type_name(const std::string& name) const;

  /// The value, or null if the key is absent. Throws PluginError if the name has another type.
  template <typename T>
  const T* find(const Key<T>& key) const {
    const auto it = entries_.find(key.name());
    if (it == entries_.end()) return nullptr;
    check_type(it->second, key.name(), std::type_index(typeid(T)), Key<T>::type_name(), "read");
    return std::any_cast<T>(&it->second.value);
  }
  /// The value; throws PluginError naming the key, its type and the keys present if it is
  /// absent (or if the name has another type).
  template <typename T>
  const T& get(const Key<T>& key) const {
    if (const T* value = find(key)) return *value;
    throw_missing(key.name(), Key<T>::type_name());
  }

 private:
  struct Entry {
    std::any value;  ///< empty once erased or cleared
    std::type_index type;
    std::string type_name;
  };
  template <typename T>
  Entry& entry_for(const Key<T>& key, const char* what) {
    const std::type_index type(typeid(T));
    auto it = entries_.find(key.name());
    if (it == entries_.end()) {
      it = entries_.emplace(key.name(), Entry{std::any(), type, Key<T>::type_name()}).first;
    }
    check_type(it->second, key.name(), type, Key<T>::type_name(), what);
    return it->second;
  }
  static void check_type(const Entry& e, const std::string& name, std::type_index type,
                         const std::string& type_name, const char* what);
  [[noreturn]] void throw_missing(const std::string& name, const std::string& type_name) const;

  std::map<std::string, Entry> entries_;
};

/// Whether a skill reads or writes a key.
enum class PortAccess { read, write };
const char* port_access_name(PortAccess access);

/// One blackboard key a skill reads or writes.
struct SkillPort {
  std::string key;   ///< the key's name, e.g. "reach.leg"
  std::string type;  ///< readable type name, e.g. "pawprint::Leg"
  PortAccess access = PortAccess::read;
  /// read: the skill fails without it (required) or copes (optional);
  /// write: written every time the skill succeeds (required), or only sometimes (optional).
  bool required = true;
  std::string description;
};

/// The keys a skill reads and writes (its static `ports()`), in declaration order:
///
///   static SkillPorts ports() {
///     return SkillPorts()
///         .reads(key::kLeg, "the paw to reach with")
///         .writes(key::kCommanded, "the joints it commands");
///   }
class SkillPorts {
 public:
  template <typename T>
  SkillPorts& reads(const Key<T>& key, std::string description) {
    return add({key.name(), Key<T>::type_name(), PortAccess::read, true, std::move(description)});
  }
  template <typename T>
  SkillPorts& may_read(const Key<T>& key, std::string description) {
    return add({key.name(), Key<T>::type_name(), PortAccess::read, false, std::move(description)});
  }
  template <typename T>
  SkillPorts& writes(const Key<T>& key, std::string description) {
    return add({key.name(), Key<T>::type_name(), PortAccess::write, true, std::move(description)});
  }
  template <typename T>
  SkillPorts& may_write(const Key<T>& key, std::string description) {
    return add({key.name(), Key<T>::type_name(), PortAccess::write, false, std::move(description)});
  }
  /// A note shown with the ports, e.g. that a nested machine forwards its states' ports.
  SkillPorts& note(std::string text) {
    note_ = std::move(text);
    return *this;
  }
  SkillPorts& add(SkillPort port) {
    ports_.push_back(std::move(port));
    return *this;
  }

  const std::vector<SkillPort>& list() const { return ports_; }
  const std::string& note() const { return note_; }
  bool empty() const { return ports_.empty(); }
  /// The port of `key` with `access`, or null.
  const SkillPort* find(const std::string& key, PortAccess access) const;

 private:
  std::vector<SkillPort> ports_;
  std::string note_;
};

}  // namespace pawprint
