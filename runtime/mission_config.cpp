#include "runtime/mission_config.hpp"

#include <filesystem>
#include <stdexcept>

#include "config/yaml_reader.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::runtime {

namespace fs = std::filesystem;

std::string resolveConfigPath(const std::string& relative, const std::string& config_file, const std::string& key) {
  // The config's folder and its parents before the common search: a mission YAML names paths
  // relative to the root of the tree of configs it sits in, wherever that tree is.
  std::vector<SearchDir> dirs;
  const std::string near = "beside " + fs::path(config_file).filename().string() + " and above";
  for (fs::path dir = fs::absolute(config_file).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    dirs.push_back({dir.string(), near});
    if (dir == dir.root_path()) break;
  }
  if (auto found = tryFindDataFile(relative, dirs)) return *found;
  throw std::runtime_error(config_file + ": " + key + ": no such file: " + relative + "; " +
                           describeCandidates(dataFileCandidates(relative, dirs)));
}

MissionConfig loadMissionConfig(const std::string& path) {
  config::YamlReader yaml(path);
  MissionConfig c;
  c.source = path;
  std::string vehicle = "configs/vehicle/drone_bee.yaml", world = "configs/worlds/nominal.yaml",
              sensors = "configs/sensors/default.yaml", controller = "configs/control/flight_controller.yaml",
              estimator = "configs/estimation/ekf.yaml", tree = "trees/harvest.xml";
  yaml.read("vehicle", vehicle);
  yaml.read("world", world);
  yaml.read("sensors", sensors);
  yaml.read("controller", controller);
  yaml.read("estimator", estimator);
  yaml.read("tree", tree);
  c.vehicle = resolveConfigPath(vehicle, path, "vehicle");
  c.world = resolveConfigPath(world, path, "world");
  c.sensors = resolveConfigPath(sensors, path, "sensors");
  c.controller = resolveConfigPath(controller, path, "controller");
  c.estimator = resolveConfigPath(estimator, path, "estimator");
  c.tree = resolveConfigPath(tree, path, "tree");
  yaml.read("detector", c.detector);
  if (c.detector != "color")
    yaml.fail("detector", yaml.find("detector"), "unknown detector '" + c.detector + "' (available: color)");
  yaml.read("localization", c.localization);
  if (c.localization != "slam_like_pose_sensor")
    yaml.fail("localization", yaml.find("localization"),
              "unknown localization '" + c.localization + "' (available: slam_like_pose_sensor)");
  yaml.read("seed", c.seed);
  yaml.readInRange("rates.tick_hz", c.tick_hz, 1.0, 1000.0);
  yaml.readInRange("rates.control_hz", c.control_hz, 10.0, 1000.0);
  yaml.read("stereo_images", c.stereo_images);
  yaml.readInRange("battery_soc", c.battery_soc, 0.0, 1.0);
  yaml.readInRange("time_limit_s", c.time_limit_s, 1.0, 1e6);
  yaml.read("kill_switch_at_s", c.kill_switch_at_s);
  yaml.read("pose_outage_at_s", c.pose_outage_at_s);
  yaml.read("pose_outage_s", c.pose_outage_s);
  yaml.read("rgbd_outage_at_s", c.rgbd_outage_at_s);
  yaml.read("rgbd_outage_s", c.rgbd_outage_s);
  yaml.read("pose_bias_at_s", c.pose_bias_at_s);
  yaml.read("pose_bias_x", c.pose_bias_x);
  yaml.read("fruit_map_random_walk", c.fruit_map_random_walk);
  // Scenario overrides (what a campaign varies), so that any campaign mission can be re-flown
  // alone from a config file.
  yaml.read("apple_count", c.apple_count);
  yaml.readInRange("mean_wind_x", c.mean_wind_x, -5.0, 5.0);
  yaml.read("turbulence", c.turbulence);
  return c;
}

}  // namespace dronebee::runtime
