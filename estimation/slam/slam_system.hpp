#pragma once
// The stereo SLAM behind one call per frame: rectification (for a raw rig), the front end on
// both images, stereo matching, tracking against the local map, and, when tracking asks for
// one, a keyframe with its local mapping, all in step (the same frames give the same poses).
//
// Frames: the pose of the rectified left camera, T_world_camera, and, when the camera-to-body
// transform is given, of the body: T_world_body = T_world_camera T_camera_body; the world is then
// the first frame's body frame (else its camera frame). IMU samples (optional) are integrated
// between frames (gyro only, no bias) to predict the rotation; they need the camera-to-body
// transform. Lost for longer than tracking.recently_lost_s, a new map starts at the pose the
// motion model predicts, so the world frame stays the same.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/slam/image_view.hpp"
#include "estimation/slam/map.hpp"
#include "estimation/slam/slam_params.hpp"
#include "estimation/slam/stereo_calibration.hpp"
#include "estimation/slam/stereo_rectifier.hpp"
#include "estimation/slam/tracking.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::estimation::slam {

struct SlamOutput {
  std::int64_t stamp = 0;  // ns
  TrackingState state = TrackingState::kNotInitialised;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  /// T_world_body with the camera-to-body transform, else T_world_camera.
  Eigen::Isometry3d T_world_output = Eigen::Isometry3d::Identity();
  /// Of T_world_output: [position (m), world-frame rotation error (rad)] (the EKF's pose update).
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  bool covariance_ok = false;
  int features = 0, stereo_matches = 0, inliers = 0;
  bool keyframe = false;          // a keyframe was made of this frame
  bool new_map = false;           // the map started (again) with this frame
  int keyframes = 0, points = 0;  // good ones in the map
};

/// A frame's pose as the map last knows it: relative to its reference keyframe (refined by the
/// local bundle adjustment afterwards), or fixed once its map was given up.
struct TrajectoryEntry {
  std::int64_t stamp = 0;
  TrackingState state = TrackingState::kNotInitialised;
  Eigen::Isometry3d T_world_output = Eigen::Isometry3d::Identity();
};

class SlamSystem {
 public:
  /// A rig whose images come rectified (KITTI): `camera` is its geometry.
  SlamSystem(const SlamParams& params, const RectifiedGeometry& camera,
             const std::optional<Eigen::Isometry3d>& T_body_camera = std::nullopt);
  /// A raw rig, rectified here; `T_body_cam0` is the raw left camera's pose in the body.
  SlamSystem(const SlamParams& params, const StereoCalibration& calibration,
             const std::optional<Eigen::Isometry3d>& T_body_cam0 = std::nullopt);
  ~SlamSystem();
  SlamSystem(const SlamSystem&) = delete;
  SlamSystem& operator=(const SlamSystem&) = delete;

  /// An IMU sample (stamps increasing); ignored without the camera-to-body transform.
  void addImu(const services::ImuSample& sample);
  /// One stereo pair at `stamp` ns (increasing). Throws std::invalid_argument for an empty
  /// image, one of the wrong size, or a stamp not after the last.
  SlamOutput processFrame(std::int64_t stamp, const ImageView& left, const ImageView& right);

  /// Every processed frame, with the poses the map holds now.
  std::vector<TrajectoryEntry> trajectory() const;
  const Map& map() const;
  const RectifiedGeometry& camera() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dronebee::estimation::slam
