#pragma once
// Every service a mission leaf may call, as the runtime composes them for one configuration (the
// simulator or the drone). A null pointer means "not available here": trees whose leaves need it
// do not build (checked before take-off, see runtime/harvest_leaves.hpp).
#include "services/flight_control.hpp"
#include "services/fruit_map.hpp"
#include "services/fruit_perception.hpp"
#include "services/gripper.hpp"
#include "services/localization.hpp"
#include "services/rig_search.hpp"
#include "services/safety.hpp"
#include "services/service_call_logger.hpp"
#include "services/vehicle_geometry.hpp"

namespace dronebee::services {

struct MissionServices {
  FlightControl* flight = nullptr;
  Localization* localization = nullptr;
  FruitMap* fruit_map = nullptr;
  FruitPerception* perception = nullptr;
  Gripper* gripper = nullptr;
  KillSwitch* kill_switch = nullptr;
  BatteryMonitor* battery = nullptr;
  RigSearch* search = nullptr;
  VehicleGeometry geometry;
  /// Where leaves log the calls they make; never null (the null logger by default).
  ServiceCallLogger* logger = &nullServiceCallLogger();
};

}  // namespace dronebee::services
