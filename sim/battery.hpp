#pragma once
// 6S LiPo pack: open-circuit voltage from a state-of-charge table, a series internal resistance,
// and charge drawn by the electrical power of the rotors plus a constant avionics load. The
// terminal voltage solves V = OCV - I R with I = P / V (constant-power load).
#include "description/vehicle_params.hpp"
#include "services/battery_state.hpp"

namespace dronebee::sim {

class Battery {
 public:
  explicit Battery(const description::BatteryParams& params);

  /// Draws `shaft_power` (W, all rotors) for dt seconds.
  void update(double dt, double shaft_power);
  double openCircuitVoltage() const;
  double terminalVoltage() const { return voltage_; }
  double current() const { return current_; }
  double stateOfCharge() const { return soc_; }
  void setStateOfCharge(double soc);
  /// Terminal voltage that a given shaft power would give right now (no charge drawn).
  double terminalVoltageAt(double shaft_power) const;
  services::BatteryState state(bt::Nanoseconds stamp) const;

 private:
  description::BatteryParams p_;
  double soc_;
  double voltage_;
  double current_ = 0.0;
};

}  // namespace dronebee::sim
