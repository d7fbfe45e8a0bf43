// SPDX-License-Identifier: Apache-2.0
// Implemented by the `state_machine` skill, so that the machine running it can tell it which
// state it sits in (its states are then named "outer/inner" in events and logs).
#pragma once

#include <string>

namespace pawprint::state_machine {

class NestedMachine {
 public:
  virtual ~NestedMachine() = default;
  /// Called before configure().
  virtual void set_state_prefix(std::string prefix) = 0;
};

}  // namespace pawprint::state_machine
