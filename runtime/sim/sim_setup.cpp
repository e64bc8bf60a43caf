#include "runtime/sim/sim_setup.hpp"

#include "sim/config_loader.hpp"

namespace dronebee::runtime {

sim::SimulatorConfig simulatorConfigFor(const MissionConfig& c) {
  auto s = sim::SimulatorConfig::fromFiles(c.vehicle, c.world, c.sensors);
  s.vehicle.battery.initial_soc = c.battery_soc;
  s.sensors.stereo.enabled = c.stereo_images;
  s.enable_labels = false;  // ground truth boxes are for scoring detectors, not for flying
  if (c.apple_count >= 0) s.world.apples.count = c.apple_count;
  s.world.turbulence.mean_wind.x() += c.mean_wind_x;
  if (!c.turbulence) s.world.turbulence.enabled = false;
  return s;
}

LinkFaults linkFaultsAt(const MissionConfig& c, double now_s) {
  LinkFaults f;
  f.drop_poses = c.pose_outage_at_s >= 0 && now_s >= c.pose_outage_at_s && now_s < c.pose_outage_at_s + c.pose_outage_s;
  if (c.pose_bias_at_s >= 0 && now_s >= c.pose_bias_at_s) f.pose_bias_x = c.pose_bias_x;
  f.drop_frames = c.rgbd_outage_at_s >= 0 && now_s >= c.rgbd_outage_at_s && now_s < c.rgbd_outage_at_s + c.rgbd_outage_s;
  return f;
}

OnboardGeometry onboardGeometry(const sim::VehicleParams& vehicle, const sim::SensorParams& sensors) {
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
  return onboardGeometry(sim::loadVehicleParams(vehicle_yaml), sim::loadSensorParams(sensors_yaml));
}

}  // namespace dronebee::runtime
