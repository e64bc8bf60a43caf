#include "runtime/onboard_geometry.hpp"

#include "sim/config_loader.hpp"

namespace dronebee::runtime {

OnboardGeometry onboardGeometry(const sim::VehicleParams& vehicle, const sim::SensorParams& sensors) {
  OnboardGeometry g;
  g.color_intrinsics = sensors.rgbd.color.intrinsics;
  g.camera_position_body = sensors.rgbd.color.position;
  g.body_to_camera = sensors.rgbd.color.body_to_camera;
  g.depth_noise_coeff = sensors.rgbd.depth.coeff;
  g.jaw_center_body = vehicle.jaw.jaw_center;
  g.stroke_max = vehicle.jaw.stroke_max;
  return g;
}

OnboardGeometry onboardGeometryFromFiles(const std::string& vehicle_yaml, const std::string& sensors_yaml) {
  return onboardGeometry(sim::loadVehicleParams(vehicle_yaml), sim::loadSensorParams(sensors_yaml));
}

}  // namespace dronebee::runtime
