#pragma once
// Reading the world files (configs/worlds/*.yaml; the vehicle and sensor descriptions are read by
// description/description_files.hpp). Every error a user can cause (missing file, bad YAML, a
// missing key, a wrong type or an out-of-range value) throws config::ConfigError with the file,
// the key and the line.
#include <string>

#include "sim/world_params.hpp"

namespace dronebee::sim {

WorldParams loadWorldParams(const std::string& path);

}  // namespace dronebee::sim
