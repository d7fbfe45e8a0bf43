// SPDX-License-Identifier: Apache-2.0
// A joint command: target angles for some joints, each written by one named producer.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "pawprint/core/types.hpp"

namespace pawprint {

struct JointCommand {
  /// Target angle per joint in radians; nullopt leaves the joint where it was last commanded.
  std::array<std::optional<double>, kJointCount> target_rad{};
  bool empty() const;
  int count() const;
};

/// Builds one tick's JointCommand and enforces "one producer per joint per tick".
class JointCommandBuilder {
 public:
  /// Sets `joint` to `value_rad` on behalf of `producer`. Throws PluginError naming both producers
  /// if another producer already set this joint in this tick. The same producer may overwrite.
  void set(JointId joint, double value_rad, const std::string& producer);
  /// Sets the three joints of a leg.
  void set_leg(Leg leg, const LegAngles& angles_rad, const std::string& producer);
  void set_head(const HeadAngles& head, const std::string& producer);
  const JointCommand& command() const { return command_; }
  /// Who set `joint` this tick ("" if nobody).
  const std::string& producer(JointId joint) const { return producers_[index_of(joint)]; }

 private:
  JointCommand command_;
  std::array<std::string, kJointCount> producers_{};
};

}  // namespace pawprint
