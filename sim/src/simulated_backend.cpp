// SPDX-License-Identifier: Apache-2.0
#include "pawprint/sim/simulated_backend.hpp"

#include "pawprint/runtime/pipeline.hpp"

namespace pawprint::sim {

SimulatedBackend::~SimulatedBackend() = default;  // the key function: one typeinfo, here

SimulatedBackend* simulated_backend_of(const Pipeline& pipeline) {
  return dynamic_cast<SimulatedBackend*>(pipeline.backend());
}

Simulator* simulator_of(const Pipeline& pipeline) {
  SimulatedBackend* backend = simulated_backend_of(pipeline);
  return backend == nullptr ? nullptr : &backend->simulator();
}

}  // namespace pawprint::sim
