// SPDX-License-Identifier: Apache-2.0
// Skill test doubles for the state machine tests (linked into test_behavior only):
//   test_outcome   finishes with `outcome` on its after_ticks-th tick of a visit (0: never);
//                  with visits_key, adds 1 to that blackboard int on the first tick of a visit
//   test_listener  never finishes; hold()s a mark_seen connection that counts into
//                  listener_calls
//   test_throws    tick() throws
// Every activate, tick and deactivate is appended to trace() as "activate INSTANCE", ...
#pragma once

#include <string>
#include <vector>

namespace pawprint::test {

std::vector<std::string>& trace();
extern int listener_calls;

}  // namespace pawprint::test
