#pragma once
// The onboard geometry from the simulator's vehicle and sensor descriptions (the same files the
// onboard stack reads on the drone): one source of truth for the jaw and the RGB-D camera.
#include "runtime/mission_core.hpp"
#include "sim/sensor_params.hpp"
#include "sim/vehicle_params.hpp"

namespace dronebee::runtime {

OnboardGeometry onboardGeometry(const sim::VehicleParams& vehicle, const sim::SensorParams& sensors);

}  // namespace dronebee::runtime
