#pragma once
// Reading the simulator's YAML files. Every error a user can cause (missing file, bad YAML, a
// missing key, a wrong type or an out-of-range value) throws ConfigError with the file, the key
// and the line.
#include <stdexcept>
#include <string>

#include "sim/sensor_params.hpp"
#include "sim/vehicle_params.hpp"
#include "sim/world_params.hpp"

namespace dronebee::sim {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

VehicleParams loadVehicleParams(const std::string& path);
WorldParams loadWorldParams(const std::string& path);
SensorParams loadSensorParams(const std::string& path);

}  // namespace dronebee::sim
