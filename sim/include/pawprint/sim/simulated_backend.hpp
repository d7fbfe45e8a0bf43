// SPDX-License-Identifier: Apache-2.0
// What the sim library needs from a backend plugin built on the Simulator: the simulator itself
// and a way to rebuild it in another world. The mujoco_sim plugin implements this interface, so
// the library (episode runner, evaluation) reaches the simulator behind a pipeline without knowing
// the plugin's class: the plugin depends on pawprint_sim, never the other way round.
#pragma once

#include "pawprint/sim/simulator.hpp"
#include "pawprint/sim/world.hpp"

namespace pawprint {
class Pipeline;
}

namespace pawprint::sim {

class SimulatedBackend {
 public:
  virtual ~SimulatedBackend();
  /// The supervisor: ground truth, marks, reset. Valid after configure().
  virtual Simulator& simulator() = 0;
  /// Replaces the simulator by one built in `world` (same robot, same options; time 0). For
  /// evaluation's world variants (episode.hpp); call it before the pipeline is activated, since
  /// it invalidates any Simulator reference taken before.
  virtual void rebuild_world(World world) = 0;
};

/// The simulated backend of a pipeline, or null if its backend is not one (mujoco_sim).
SimulatedBackend* simulated_backend_of(const Pipeline& pipeline);
/// The Simulator behind a pipeline whose backend is mujoco_sim, or null for any other backend.
/// (The supervisor API is simulator.hpp.)
Simulator* simulator_of(const Pipeline& pipeline);

}  // namespace pawprint::sim
