#pragma once
// How a mission configuration sets up the simulator: its files with the scenario's overrides, and
// the scenario's failure injection on the sensor link. Used by SimSide (SimMission and the
// dronebee_sim ROS node).
#include "runtime/mission_config.hpp"
#include "runtime/mission_core.hpp"
#include "sim/simulator.hpp"

namespace dronebee::runtime {

/// The simulator's config for a mission: its files plus the scenario knobs (start charge, apple
/// count, extra wind, turbulence off, stereo on or off; no ground-truth labels).
sim::SimulatorConfig simulatorConfigFor(const MissionConfig& c);

/// The scenario's failure injection on the sensor link at `now_s` (SimMission and dronebee_sim
/// apply the same): SLAM lost (poses dropped), SLAM drifting along x, the camera link down.
struct LinkFaults {
  bool drop_poses = false;
  double pose_bias_x = 0.0;  // m, added to every pose's x
  bool drop_frames = false;
};
LinkFaults linkFaultsAt(const MissionConfig& c, double now_s);

}  // namespace dronebee::runtime
