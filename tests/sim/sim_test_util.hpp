#pragma once
// Shared set-up for the simulator tests: the repository's default configs, cameras off, calm air.
#include <string>

#include "sim/simulator.hpp"

namespace dronebee::sim::testing {

inline std::string repoPath(const std::string& relative) {
  return std::string(DRONEBEE_SOURCE_DIR) + "/" + relative;
}

inline SimulatorConfig defaultConfig(const std::string& world = "nominal") {
  SimulatorConfig c = SimulatorConfig::fromFiles(repoPath("configs/vehicle/drone_bee.yaml"),
                                                 repoPath("configs/worlds/" + world + ".yaml"),
                                                 repoPath("configs/sensors/default.yaml"));
  c.enable_cameras = false;
  c.world.turbulence.enabled = false;
  return c;
}

/// Steps `seconds` of sim time in 1 ms steps, holding the vehicle still if `jig` is set.
inline void run(Simulator& sim, double seconds, const services::VehicleState* jig = nullptr) {
  const int steps = static_cast<int>(seconds * 1000.0 + 0.5);
  for (int i = 0; i < steps; ++i) {
    if (jig) sim.setVehicleState(*jig);
    sim.step(kPhysicsStep);
  }
}

}  // namespace dronebee::sim::testing
