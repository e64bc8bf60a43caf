#pragma once
// Safety inputs in simulation: a kill switch pressed at scripted times (a ground-station operator
// in a test scenario) and the simulated battery's telemetry.
#include <vector>

#include "services/safety.hpp"

namespace dronebee::sim {
class Simulator;
}

namespace dronebee::runtime {

class ScriptedKillSwitch final : public services::KillSwitch {
 public:
  /// Pressed from `press_at` (clock time) on; negative = never.
  ScriptedKillSwitch(const bt::Clock& clock, bt::Nanoseconds press_at) : clock_(clock), press_at_(press_at) {}
  bool pressed() const override { return press_at_ >= 0 && clock_.now() >= press_at_; }

 private:
  const bt::Clock& clock_;
  bt::Nanoseconds press_at_;
};

class SimBatteryMonitor final : public services::BatteryMonitor {
 public:
  explicit SimBatteryMonitor(const sim::Simulator& sim) : sim_(sim) {}
  services::BatteryState battery() const override;

 private:
  const sim::Simulator& sim_;
};

}  // namespace dronebee::runtime
