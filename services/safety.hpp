#pragma once
// Safety inputs the mission's reactive guards read: the ground station's kill switch and the
// battery. (On the drone both arrive as ROS topics; in simulation the runtime scripts them.)
#include "services/battery_state.hpp"

namespace dronebee::services {

class KillSwitch {
 public:
  virtual ~KillSwitch() = default;
  virtual bool pressed() const = 0;
};

class BatteryMonitor {
 public:
  virtual ~BatteryMonitor() = default;
  virtual BatteryState battery() const = 0;
};

}  // namespace dronebee::services
