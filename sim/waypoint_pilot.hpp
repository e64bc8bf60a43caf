#pragma once
// The simulator's own test pilot, used by `dronebee sim record` to fly a trajectory so that the
// recorded IMU, images and ground truth are physically consistent. It is NOT the paper's
// controller (control/ holds TMAF/DA and Lee): a plain PD position loop with acceleration
// feed-forward, output as the DJI-style AttitudeCommand the emulated autopilot takes.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "services/attitude_command.hpp"
#include "services/geometry.hpp"
#include "sim/world_params.hpp"

namespace dronebee::sim {

struct Waypoint {
  double t = 0.0;                                      // s from the start
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world
  double yaw = 0.0;                                    // rad
};

/// Time-parameterised reference through waypoints (smoothstep between them: zero velocity at each).
class Trajectory {
 public:
  explicit Trajectory(std::vector<Waypoint> waypoints);
  /// Built-in names: "hover", "approach", "survey"; otherwise a YAML file with
  /// `waypoints: [{t: s, position: [x, y, z], yaw_deg: d}, ...]`. Throws config::ConfigError.
  static Trajectory load(const std::string& name_or_file, const WorldParams& world);
  void sample(double t, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a, double* yaw) const;
  double duration() const { return waypoints_.back().t; }

 private:
  std::vector<Waypoint> waypoints_;
};

class WaypointPilot {
 public:
  explicit WaypointPilot(Trajectory trajectory);
  /// Command for the current true state at time t (s); `hover_percent` from the simulator.
  services::AttitudeCommand command(double t, const services::VehicleState& state, double hover_percent) const;

 private:
  Trajectory trajectory_;
};

}  // namespace dronebee::sim
