#pragma once
// One mission configuration: which world, vehicle, sensors, estimator, controller, detector and
// tree, the loop rates, and the scenario knobs (seed, start charge, kill switch, time limit).
#include <cstdint>
#include <string>

#include "config/bounds.hpp"

namespace dronebee::runtime {

struct MissionConfig {
  std::string source;                                                // the YAML file it came from
  std::string vehicle, world, sensors, controller, estimator, tree;  // resolved paths
  std::string detector = "color";                                    // perception::detectorNames()
  /// The learned detector's TorchScript file (resolved path): `detector_model:`, else for
  /// `detector: ffd` the committed model (perception::kFfdCommittedModel); empty for `color`.
  std::string detector_model;
  std::string localization = "slam_like_pose_sensor";
  std::uint64_t seed = 1;
  double tick_hz = 50.0;
  double control_hz = 100.0;
  bool stereo_images = false;
  double battery_soc = 1.0;
  double time_limit_s = 900.0;
  double kill_switch_at_s = -1.0;  // -1: never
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

/// The bounds of the mission YAML's numbers, declared once: loadMissionConfig() checks the file's
/// keys against them, and `dronebee run` the options that override the same keys (--seed,
/// --battery, --time-limit, --kill-switch-at, --apples), so both accept the same values.
namespace mission_bounds {
using config::Bound;
inline constexpr Bound kSeed = Bound::wholeIn(0);                                   // seed
inline constexpr Bound kTickHz = Bound::closed(1.0, 1000.0);                        // rates.tick_hz
inline constexpr Bound kControlHz = Bound::closed(10.0, 1000.0);                    // rates.control_hz
inline constexpr Bound kBatterySoc = Bound::closed(0.0, 1.0);                       // battery_soc
inline constexpr Bound kTimeLimit = Bound::above(0.0);                              // time_limit_s
inline constexpr Bound kKillSwitchAt = Bound::atLeast(0.0).orExactly(-1, "never");  // kill_switch_at_s
/// apple_count: how many apples to place (the option --apples); the YAML key also takes -1,
/// "the world file's count", its default.
inline constexpr Bound kAppleCount = Bound::wholeIn(0, 1000);
inline constexpr Bound kMeanWindX = Bound::closed(-5.0, 5.0);                      // mean_wind_x
inline constexpr Bound kInjectionAt = Bound::atLeast(0.0).orExactly(-1, "never");  // *_outage_at_s, pose_bias_at_s
inline constexpr Bound kDuration = Bound::atLeast(0.0);                            // *_outage_s
inline constexpr Bound kPoseBiasX = Bound::closed(-100.0, 100.0);                  // pose_bias_x
inline constexpr Bound kRandomWalk = Bound::atLeast(0.0).orExactly(-1, "the map's default");  // fruit_map_random_walk
}  // namespace mission_bounds

/// Reads a mission YAML (`path` as given: callers look it up with findDataFile). The paths it
/// names resolve as resolveConfigPath does, and must all be given (vehicle, world, sensors,
/// controller, estimator, tree). Throws std::runtime_error (config::ConfigError) naming the file,
/// the line and the key: a value out of its mission_bounds, an unknown key (with the nearest
/// known one), a duplicate key, a missing file key, an empty or non-mapping file.
MissionConfig loadMissionConfig(const std::string& path);

/// `relative` as given (working directory), else beside `config_file` or in a folder above it,
/// else by the common search (runtime/data_files.hpp: $DRONEBEE_CONFIG_DIR, the source tree).
/// Throws std::runtime_error "CONFIG: KEY: no such file: RELATIVE; looked in ..." otherwise.
std::string resolveConfigPath(const std::string& relative, const std::string& config_file, const std::string& key);

}  // namespace dronebee::runtime
