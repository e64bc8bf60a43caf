#pragma once
// One mission configuration: which world, vehicle, sensors, estimator, controller, detector and
// tree, the loop rates, and the scenario knobs (seed, start charge, kill switch, time limit).
#include <cstdint>
#include <string>

namespace dronebee::runtime {

struct MissionConfig {
  std::string source;                                                // the YAML file it came from
  std::string vehicle, world, sensors, controller, estimator, tree;  // resolved paths
  std::string detector = "color";
  std::string localization = "slam_like_pose_sensor";
  std::uint64_t seed = 1;
  double tick_hz = 50.0;
  double control_hz = 100.0;
  bool stereo_images = false;
  double battery_soc = 1.0;
  double time_limit_s = 900.0;
  double kill_switch_at_s = -1.0;
  // Scenario overrides of the world file (experiments and campaigns); negative = keep the file's.
  int apple_count = -1;
  double mean_wind_x = 0.0;  // m/s, added to the world's mean wind
  bool turbulence = true;
  /// Failure injection: poses stop reaching the estimator at this time (SLAM lost), for this long.
  double pose_outage_at_s = -1.0;
  double pose_outage_s = 1e9;
  /// Failure injection (tracker outage: the camera link drops): no RGB-D frame reaches
  /// perception from this time, for this long.
  double rgbd_outage_at_s = -1.0;
  double rgbd_outage_s = 0.0;
  /// Failure injection (SLAM drift): from this time the pose sensor's positions are off by this
  /// much along world x (m), as when SLAM drifts after the map of the fruit was made.
  double pose_bias_at_s = -1.0;
  double pose_bias_x = 0.0;
  /// The fruit map's motion prior (estimation::FruitMapParams::random_walk, m/sqrt(s)); negative
  /// keeps the map's default, which is tuned for apples hanging still (sway fuses away). An
  /// experiment that moves an apple on purpose (Exp "servo") says so here.
  double fruit_map_random_walk = -1.0;
};

/// Reads a mission YAML (`path` as given: callers look it up with findDataFile). The paths it
/// names resolve as resolveConfigPath does. Throws std::runtime_error naming the file, key and line.
MissionConfig loadMissionConfig(const std::string& path);

/// `relative` as given (working directory), else beside `config_file` or in a folder above it,
/// else by the common search (runtime/data_files.hpp: $DRONEBEE_CONFIG_DIR, the source tree).
/// Throws std::runtime_error "CONFIG: KEY: no such file: RELATIVE; looked in ..." otherwise.
std::string resolveConfigPath(const std::string& relative, const std::string& config_file, const std::string& key);

}  // namespace dronebee::runtime
