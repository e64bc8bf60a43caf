#pragma once
// Exp "servo" (Kumar & Behera, RA-L 2024, Table "Visual servoing performance"): an apple held on
// a stick is moved in x, in y or in z in front of the hovering vehicle while the HoldStandoff
// leaf (trees/experiments/servo.xml) keeps the jaw 0.20 m before it. Measured against the
// simulator's ground truth (which the leaves never see): per world axis the deviation of the
// jaw centre from where it should be (the apple centre less `standoff` along the reference
// heading and `below` under it), and the yaw deviation from that heading, over the whole motion. The mission's
// conditions stay on: depth noise, wind and turbulence as in the world file; no sway (a stick).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "runtime/mission_config.hpp"

namespace dronebee::experiments {

struct ServoExperimentParams {
  std::uint64_t seed = 1;  // trial k of axis a flies seed + 10 a + k (a = 0, 1, 2 for x, y, z)
  int trials_per_axis = 3;
  std::string shape = "sine";  // "sine" or "steps" (sim/stick_motion.hpp)
  double amplitude = 0.10;     // m, along the moved axis
  double period = 10.0;        // s
  int cycles = 2;              // periods moved (measured over all of them)
  double settle_s = 5.0;       // HoldStandoff runs this long on the resting apple first
  double standoff = 0.20;      // m, jaw centre before the apple centre (the paper's 0.20 m)
  // m, jaw centre below the apple centre. With the simulator's RGB-D mount (configs/sensors:
  // 2 cm under the arm root, looking along the arm) the open jaw hides 88 % of an apple held
  // level with it at 0.20 m, and the colour track is lost within a second; 6 cm lower, 74 % of
  // the apple shows above the jaw, but in z motion the vehicle's lag brings the jaw back over the
  // apple and every z trial loses it; 10 cm lower all three axes hold (docs/mission/servo.md).
  // 0 flies the paper's level pose.
  double below = 0.10;
  /// s, HoldStandoff's lead: how far ahead it extrapolates the apple's estimate at its velocity.
  double lead = 0.0;
  /// m/sqrt(s), the fruit map's motion prior for this experiment (runtime::MissionConfig::
  /// fruit_map_random_walk). The map's default (2 mm/sqrt(s), the pose sensor's drift) is for
  /// apples that hang still; with it the fused estimate trails the stick's apple by about a
  /// second. A walk q lets the estimate keep up when its growth per frame, q sqrt(dt), exceeds
  /// the apple's motion per frame, v_max dt: q >= v_max sqrt(dt) = 6.3 cm/s x sqrt(1/30 s) =
  /// 1.15 cm/sqrt(s) for the default motion (2 pi A / T); 2 cm/sqrt(s) clears it.
  double map_random_walk = 0.02;
  // m, world, the stick's rest position: 0.25 m above the hover altitude (1 m), so that the
  // camera sees it over the vehicle's own open jaw when the target is selected (level with the
  // jaw, the jaw sits on the line of sight and the map's sight check rejects the apple).
  Eigen::Vector3d apple = Eigen::Vector3d(1.3, 0.0, 1.25);
  double apple_radius = 0.04;  // m
  std::string tree = "trees/experiments/servo.xml";
  double start_limit_s = 60.0;  // sim time by which the hold must have started
};

/// Running per-axis statistics of |deviation| (exactly poolable across trials).
struct DeviationStats {
  long n = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  double yaw_sum = 0, yaw_sum_sq = 0, yaw_max = 0;  // rad

  void add(const Eigen::Vector3d& deviation, double yaw_deviation);
  void merge(const DeviationStats& other);
  Eigen::Vector3d mean() const;   // m, mean |deviation| per axis
  Eigen::Vector3d stdev() const;  // m, standard deviation of |deviation| per axis
  double yawMean() const;         // rad
  double yawStdev() const;        // rad
};

struct ServoTrial {
  char axis = 'x';  // the axis the stick moves along
  std::uint64_t seed = 1;
  std::string error;          // set when the trial could not be measured (with why)
  double motion_start_s = 0;  // sim time the stick started moving
  double track_lost_s = 0;    // time during the motion that perception reported the track lost
  DeviationStats stats;
};

struct ServoGroup {
  std::string group;  // "moved in x", ..., "all"
  int trials = 0, failed = 0;
  DeviationStats stats;
};

/// One trial: builds the mission (the base configuration with no hanging apples and the servo
/// tree), adds the stick apple, flies to the hold, settles, moves the stick and measures.
ServoTrial runServoTrial(const runtime::MissionConfig& base, const ServoExperimentParams& params, char axis,
                         std::uint64_t seed);
/// Every trial, x then y then z, in `jobs` threads; `on_done` (serialised) as each finishes.
std::vector<ServoTrial> runServoExperiment(
    const runtime::MissionConfig& base, const ServoExperimentParams& params, int jobs,
    const std::function<void(const ServoTrial&, std::size_t, std::size_t)>& on_done);
std::vector<ServoGroup> summarizeServo(const std::vector<ServoTrial>& trials);
void printServoSummary(const std::vector<ServoGroup>& groups, std::ostream& out);
/// One row per trial, then one per group: the figures of the JSON, in cm and degrees.
std::string servoToCsv(const std::vector<ServoTrial>& trials, const std::vector<ServoGroup>& groups);
std::string servoToJson(const ServoExperimentParams& params, const std::vector<ServoTrial>& trials,
                        const std::vector<ServoGroup>& groups);

}  // namespace dronebee::experiments
