#include "runtime/onboard_geometry.hpp"

#include "description/description_files.hpp"

namespace dronebee::runtime {

OnboardGeometry onboardGeometry(const description::VehicleParams& vehicle, const description::SensorParams& sensors) {
  OnboardGeometry g;
  g.color_intrinsics = sensors.rgbd.color.intrinsics;
  g.camera_position_body = sensors.rgbd.color.position;
  g.body_to_camera = sensors.rgbd.color.body_to_camera;
  g.depth_noise_coeff = sensors.rgbd.depth.coeff;
  g.jaw_center_body = vehicle.jaw.jaw_center;
  g.stroke_max = vehicle.jaw.stroke_max;
  g.jaw_open_radius = vehicle.jaw.jaw_open_radius;
  g.jaw_closed_radius = vehicle.jaw.jaw_closed_radius;
  return g;
}

OnboardGeometry onboardGeometryFromFiles(const std::string& vehicle_yaml, const std::string& sensors_yaml) {
  return onboardGeometry(description::loadVehicleParams(vehicle_yaml), description::loadSensorParams(sensors_yaml));
}

}  // namespace dronebee::runtime
