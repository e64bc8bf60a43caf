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
  f.drop_frames =
      c.rgbd_outage_at_s >= 0 && now_s >= c.rgbd_outage_at_s && now_s < c.rgbd_outage_at_s + c.rgbd_outage_s;
  return f;
}

}  // namespace dronebee::runtime
