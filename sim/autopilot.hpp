#pragma once
// Emulated DJI-style flight controller: takes exactly what the real one takes (roll/pitch angles,
// yaw angle or rate, thrust %), runs its own attitude P loop and rate PI loop on the (ideal) FC
// attitude estimate, and mixes collective thrust and torques into per-motor ESC duties.
//
// Simplified model, named as such: the FC's own attitude estimate is the true attitude (its
// estimator error is not modelled), and thrust % maps linearly to collective thrust at the
// reference voltage (thrust% / 100 x the rotors' summed max thrust). The duty is computed from
// that nominal map, so real thrust falls as the battery sags, as on the real vehicle.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "description/vehicle_params.hpp"
#include "services/attitude_command.hpp"
#include "sim/rotors.hpp"

namespace dronebee::sim {

class Autopilot {
 public:
  /// `nominal_inertia`: about the origin, the empty vehicle (the FC does not know the payload).
  Autopilot(const description::AutopilotParams& params, const Rotors& rotors, const Eigen::Matrix3d& nominal_inertia);

  void setCommand(const services::AttitudeCommand& command);
  const services::AttitudeCommand& command() const { return command_; }
  /// One control period: returns the ESC duty (0..1) of each rotor.
  const std::vector<double>& update(double dt, const Eigen::Quaterniond& attitude, const Eigen::Vector3d& body_rate);
  void reset();
  /// Collective thrust (N) the FC asks for at a thrust percentage.
  double thrustForPercent(double percent) const;

 private:
  description::AutopilotParams p_;
  const Rotors& rotors_;
  Eigen::Matrix3d inertia_;
  Eigen::MatrixXd allocation_inverse_;  // n x 4: [T, tau_x, tau_y, tau_z] -> rotor thrusts
  services::AttitudeCommand command_;
  double yaw_setpoint_ = 0.0;
  bool yaw_initialised_ = false;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_rate_ = Eigen::Vector3d::Zero();
  bool saturated_rp_ = false;
  bool saturated_yaw_ = false;
  std::vector<double> duty_;
};

}  // namespace dronebee::sim
