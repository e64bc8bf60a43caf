#pragma once
// Reading the vehicle and sensor description files (configs/vehicle/*.yaml, configs/sensors/*.yaml).
// Both sides read the same files: the simulator builds its vehicle and sensor models from them,
// the onboard stack takes the jaw and camera geometry it needs (runtime/onboard_geometry.hpp).
// Every error a user can cause throws config::ConfigError with the file, the key and the line.
#include <string>

#include "description/sensor_params.hpp"
#include "description/vehicle_params.hpp"

namespace dronebee::description {

VehicleParams loadVehicleParams(const std::string& path);
SensorParams loadSensorParams(const std::string& path);

}  // namespace dronebee::description
