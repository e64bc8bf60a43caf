#pragma once
// Battery telemetry as a DJI-class flight controller reports it.
#include "bt_core/clock.hpp"

namespace dronebee::services {

struct BatteryState {
  bt::Nanoseconds stamp = 0;
  double voltage = 0.0;               // V, terminal (under load)
  double current = 0.0;               // A, drawn from the pack
  double state_of_charge = 1.0;       // 0..1
  double open_circuit_voltage = 0.0;  // V (ground truth; a real pack does not report it)
};

/// Energy drawn from the pack: V * I over each period, on the period's reading. One meter for
/// every place that needs the figure (the onboard telemetry, the simulator's truth).
class EnergyMeter {
 public:
  void add(const BatteryState& b, double period_s) { joules_ += b.voltage * b.current * period_s; }
  double wattHours() const { return joules_ / 3600.0; }

 private:
  double joules_ = 0.0;
};

}  // namespace dronebee::services
