// SPDX-License-Identifier: Apache-2.0
// Skill test doubles for the state machine tests (linked into test_behavior only):
//   test_outcome   finishes with `outcome` on its after_ticks-th tick of a visit (0: never);
//                  with visits_key, adds 1 to that blackboard int on the first tick of a visit
//   test_listener  never finishes; hold()s a mark_seen connection that counts into
//                  listener_calls
//   test_throws    throws in tick (default), activate or deactivate (`in`); holds a
//                  mark_seen connection counting into listener_calls while active
//   test_writer    writes `value` to key::kValue and succeeds (ports: writes it)
//   test_reader    succeeds with reason "read N", N from key::kValue (ports: requires it)
//   test_reader_double  declares key::kValue's name as a double (may read): a type clash
// Every activate, tick and deactivate is appended to trace() as "activate INSTANCE", ...
#pragma once

#include <string>
#include <vector>

#include "pawprint/core/blackboard.hpp"

namespace pawprint::test {

namespace key {
inline const Key<int> kValue{"test.value"};
}  // namespace key

std::vector<std::string>& trace();
extern int listener_calls;

}  // namespace pawprint::test
