#include "runtime/mission_config.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "config/yaml_reader.hpp"
#include "perception/detector_factory.hpp"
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
  namespace b = mission_bounds;
  config::YamlReader yaml(path);
  MissionConfig c;
  c.source = path;
  // One block per part of the file; each key is read (and checked) in its block, and finish()
  // at the end rejects any key no block asked for.

  // The files the mission is made of: every one named (no silent default), each found as
  // resolveConfigPath finds it.
  const auto file = [&](const char* key, std::string& resolved) {
    yaml.require(key);
    std::string given;
    yaml.read(key, given);
    resolved = resolveConfigPath(given, path, key);
  };
  file("vehicle", c.vehicle);
  file("world", c.world);
  file("sensors", c.sensors);
  file("controller", c.controller);
  file("estimator", c.estimator);
  file("tree", c.tree);

  // The onboard stack.
  yaml.read("detector", c.detector);
  const std::vector<std::string> detectors = perception::detectorNames();
  if (std::find(detectors.begin(), detectors.end(), c.detector) == detectors.end()) {
    std::string known;
    for (const std::string& n : detectors) known += (known.empty() ? "" : ", ") + n;
    yaml.fail("detector", yaml.find("detector"), "unknown detector '" + c.detector + "' (available: " + known + ")");
  }
  // The learned detector's weights: the file's own, else the committed model, found as the other
  // files are, so that a missing model is reported here with where it was looked for.
  std::string model;
  yaml.read("detector_model", model);
  if (!model.empty()) {
    c.detector_model = resolveConfigPath(model, path, "detector_model");
  } else if (c.detector == "ffd") {
    c.detector_model = resolveConfigPath(perception::kFfdCommittedModel, path, "detector (the committed FFD model)");
  }
  yaml.read("localization", c.localization);
  if (c.localization != "slam_like_pose_sensor")
    yaml.fail("localization", yaml.find("localization"),
              "unknown localization '" + c.localization + "' (available: slam_like_pose_sensor)");
  yaml.read("stereo_images", c.stereo_images);
  yaml.readInRange("fruit_map_random_walk", c.fruit_map_random_walk, b::kRandomWalk);

  // rates:
  yaml.readInRange("rates.tick_hz", c.tick_hz, b::kTickHz);
  yaml.readInRange("rates.control_hz", c.control_hz, b::kControlHz);

  // The scenario (what `dronebee run` options and campaigns vary), so that any campaign mission
  // can be re-flown alone from a config file.
  yaml.read("seed", c.seed);
  if (!b::kSeed.admits(static_cast<double>(c.seed)))
    yaml.fail("seed", yaml.find("seed"), b::kSeed.check(static_cast<double>(c.seed)));
  yaml.readInRange("battery_soc", c.battery_soc, b::kBatterySoc);
  yaml.readInRange("time_limit_s", c.time_limit_s, b::kTimeLimit);
  yaml.readInRange("kill_switch_at_s", c.kill_switch_at_s, b::kKillSwitchAt);
  double apples = c.apple_count;
  yaml.readInRange("apple_count", apples, b::kAppleCount.orExactly(-1, "the world file's count"));
  c.apple_count = static_cast<int>(apples);
  yaml.readInRange("mean_wind_x", c.mean_wind_x, b::kMeanWindX);
  yaml.read("turbulence", c.turbulence);

  // Failure injection.
  yaml.readInRange("pose_outage_at_s", c.pose_outage_at_s, b::kInjectionAt);
  yaml.readInRange("pose_outage_s", c.pose_outage_s, b::kDuration);
  yaml.readInRange("rgbd_outage_at_s", c.rgbd_outage_at_s, b::kInjectionAt);
  yaml.readInRange("rgbd_outage_s", c.rgbd_outage_s, b::kDuration);
  yaml.readInRange("pose_bias_at_s", c.pose_bias_at_s, b::kInjectionAt);
  yaml.readInRange("pose_bias_x", c.pose_bias_x, b::kPoseBiasX);

  yaml.finish();
  return c;
}

}  // namespace dronebee::runtime
