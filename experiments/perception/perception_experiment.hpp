#pragma once
// `dronebee experiment perception`: the camera flown over the rig in the simulator on a scripted
// lawn-mower path (the vehicle is placed on the path every millisecond, so the pass is exactly
// repeatable), with the detector, depth-to-3-D and the instance map running on every RGB-D frame,
// scored against the simulator's ground truth. Several detectors can run on the same frames, each
// with its own depth-to-3-D and map, so that they are compared on exactly the same input.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "experiments/perception/detection_metrics.hpp"
#include "perception/detector_factory.hpp"

namespace dronebee::experiments {

struct PerceptionExperimentOptions {
  std::string vehicle_yaml = "configs/vehicle/drone_bee.yaml";
  std::string world_yaml = "configs/worlds/nominal.yaml";
  std::string sensors_yaml = "configs/sensors/default.yaml";
  std::uint64_t seed = 1;
  double speed = 0.3;                // m/s along each row
  bool pose_from_sensor = true;      // the SLAM-like pose sensor (noisy, drifting); false: ground truth
  bool depth_noise = true;           // false: perfect depth (to separate the noise's share)
  int occupancy_every = 10;          // frames between depth insertions into the OctoMap
  int min_visible_pixels = 25;       // ground truth with fewer visible pixels is ignored
  double map_match_distance = 0.05;  // m, instance within this of an apple counts as that apple
  /// s, a frame whose nearest pose reading is further than this in time updates no map (the
  /// stack knows no pose for it; the pose sensor runs at ~15 Hz).
  double max_pose_gap = 0.15;
  /// The detectors run on every frame (perception::detectorNames()); an FFD without a model
  /// file runs the committed one (runtime::resolveDetectorModel).
  std::vector<perception::DetectorChoice> detectors = {perception::DetectorChoice{}};
};

struct DepthBinError {
  double depth_min = 0, depth_max = 0;  // m, apple centre depth
  int count = 0;
  double mean = 0, p95 = 0;  // m, |camera-frame centre error|
};

struct StageTime {
  std::string stage;
  double median_ms = 0, p95_ms = 0;
};

struct PerceptionExperimentResult {
  std::string detector;  // its name()
  std::string world;
  int frames = 0;
  int ignored_boxes = 0;
  int frames_without_pose = 0;             // frames with no pose reading within max_pose_gap: not mapped
  std::vector<DetectionScores> detection;  // by size range
  std::vector<DepthBinError> centroid;     // camera frame, against depth, true pose
  DepthBinError centroid_all;
  double single_reading_world_mean = 0;  // m, one frame's world estimate with the pose used
  // The map after the pass.
  int apples_seen = 0;  // apples that were detectable in enough frames to expect an instance
  int instances = 0;    // confirmed instances
  int matched = 0, duplicates = 0, false_instances = 0, missed = 0;
  double map_error_mean = 0, map_error_p95 = 0, map_error_max = 0;  // m, matched instances
  /// The error all matched instances share (their mean error vector, m): with the pose sensor,
  /// mostly its drift, which no fusion of one pass can see; and the error left without it.
  Eigen::Vector3d map_common_offset = Eigen::Vector3d::Zero();
  double map_error_less_offset_mean = 0, map_error_less_offset_p95 = 0;
  /// How far the apples moved while seen (RMS about the mean position the map is scored against,
  /// m, over the matched apples' frames): whether sway makes that reference ill-defined.
  double apple_motion_rms = 0;
  std::size_t occupied_voxels = 0;
  std::vector<StageTime> timing;
};

/// One result per detector of `options.detectors`, in that order, from one pass (the same frames
/// and poses). Throws std::runtime_error (config problems and unreadable models name the file) on
/// bad input.
std::vector<PerceptionExperimentResult> runPerceptionExperiments(const PerceptionExperimentOptions& options);

}  // namespace dronebee::experiments
