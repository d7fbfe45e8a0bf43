// SPDX-License-Identifier: Apache-2.0
// Test doubles, linked into the framework tests only (never into pawprint). They exist to drive
// the framework's failure paths: a plugin that throws in configure, one that throws in a tick, one
// that commands a joint twice, and a kinematic backend with synthetic frames.
#pragma once

#include <atomic>
#include <vector>

#include "pawprint/core/robot_backend.hpp"

namespace pawprint::test {

/// Instances of TestBackend currently alive (to check that a failed load leaves nothing behind).
extern std::atomic<int> live_backends;

/// The frame TestBackend produces at `tick`: 208x160 grey, with a 12x12 red square whose position
/// follows `tick` when `mark_visible`.
CameraFrame synthetic_frame(std::uint64_t tick, bool mark_visible, double time_s);

}  // namespace pawprint::test
