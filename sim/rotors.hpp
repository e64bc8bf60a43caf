#pragma once
// The four (or more) rotors: ESC duty -> steady-state speed proportional to duty x battery voltage
// (an open-loop ESC, so thrust per command falls as the battery sags), first-order speed lag with
// separate spin-up/spin-down constants, thrust and drag torque quadratic in speed, and rotor drag
// (the blade-flapping/induced drag force opposing in-plane airspeed, proportional to speed).
#include <vector>

#include <Eigen/Core>

#include "description/vehicle_params.hpp"
#include "sim/rigid_body.hpp"

namespace dronebee::sim {

class Rotors {
 public:
  explicit Rotors(const description::RotorParams& params);

  std::size_t count() const { return speeds_.size(); }
  /// Advances the motor lag by dt towards the speeds set by `duty` (0..1 each) at `voltage`.
  void update(double dt, const std::vector<double>& duty, double voltage, bool armed);
  void setSpeeds(const std::vector<double>& speeds) { speeds_ = speeds; }
  const std::vector<double>& speeds() const { return speeds_; }
  double thrust(std::size_t i) const;
  /// Shaft power of all rotors, W (drag torque x speed).
  double shaftPower() const;
  /// Wrench in body axes about the origin; `air_velocity_world` is the wind (m/s, world).
  Wrench wrench(const BodyState& s, const Eigen::Vector3d& air_velocity_world) const;
  /// Max thrust of one rotor at the reference voltage (what the FC's mixer assumes).
  double maxThrust() const;
  /// Rotor speed that gives `thrust` N on one rotor.
  double speedForThrust(double thrust) const;
  const description::RotorParams& params() const { return p_; }

 private:
  description::RotorParams p_;
  std::vector<double> speeds_;
};

}  // namespace dronebee::sim
