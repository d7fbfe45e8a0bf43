// SPDX-License-Identifier: Apache-2.0
// Must NOT compile (tests/layers/CMakeLists.txt): machine.hpp is private to the state_machine
// plugin's folder.
#include "machine.hpp"
