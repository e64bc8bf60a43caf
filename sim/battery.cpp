#include "sim/battery.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::sim {

Battery::Battery(const description::BatteryParams& params) : p_(params), soc_(params.initial_soc) {
  voltage_ = terminalVoltageAt(0.0);
}

double Battery::openCircuitVoltage() const {
  const auto& s = p_.soc_table;
  const auto& v = p_.ocv_per_cell;
  double cell = v.front();
  if (soc_ >= s.back()) {
    cell = v.back();
  } else if (soc_ > s.front()) {
    const auto it = std::upper_bound(s.begin(), s.end(), soc_);
    const std::size_t i = static_cast<std::size_t>(it - s.begin());
    const double t = (soc_ - s[i - 1]) / (s[i] - s[i - 1]);
    cell = v[i - 1] + t * (v[i] - v[i - 1]);
  }
  return cell * p_.cells;
}

double Battery::terminalVoltageAt(double shaft_power) const {
  const double ocv = openCircuitVoltage();
  const double power = shaft_power / p_.powertrain_efficiency + p_.avionics_power;
  const double disc = ocv * ocv - 4.0 * p_.internal_resistance * power;
  // Beyond the pack's maximum power the constant-power load collapses to the matched-load point.
  return disc > 0 ? 0.5 * (ocv + std::sqrt(disc)) : 0.5 * ocv;
}

void Battery::update(double dt, double shaft_power) {
  voltage_ = terminalVoltageAt(shaft_power);
  const double power = shaft_power / p_.powertrain_efficiency + p_.avionics_power;
  current_ = voltage_ > 0 ? power / voltage_ : 0.0;
  soc_ = std::max(0.0, soc_ - current_ * dt / (3600.0 * p_.capacity_ah));
}

void Battery::setStateOfCharge(double soc) {
  soc_ = std::clamp(soc, 0.0, 1.0);
  voltage_ = terminalVoltageAt(0.0);
}

services::BatteryState Battery::state(bt::Nanoseconds stamp) const {
  services::BatteryState s;
  s.stamp = stamp;
  s.voltage = voltage_;
  s.current = current_;
  s.state_of_charge = soc_;
  s.open_circuit_voltage = openCircuitVoltage();
  return s;
}

}  // namespace dronebee::sim
