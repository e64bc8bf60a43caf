#pragma once
// Frame-to-map tracking of a rectified stereo camera.
//
// Each frame: a pose prediction (constant velocity: the last frame-to-frame motion again, its
// rotation replaced by the IMU's between the frames when given), the local map (the points of
// the reference keyframe, its most covisible keyframes and the last keyframe), search by
// projection around the predicted pose (the window doubled up to twice if too few match), a
// motion-only optimisation (pose_optimizer.hpp), a second search in a tight window around the
// optimised projections and a second optimisation. The frame is tracked when at least
// min_inliers observations survive; untracked, the pose coasts on the prediction
// ("recently lost") until recently_lost_s have passed ("lost": the caller starts a new map).
// A keyframe is asked for when the inliers fall under kf_ratio x the reference keyframe's
// points, or under kf_min_inliers, or kf_max_interval_s after the last keyframe.
#include <cstdint>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/slam/frame.hpp"
#include "estimation/slam/map.hpp"
#include "estimation/slam/slam_params.hpp"

namespace dronebee::estimation::slam {

enum class TrackingState { kNotInitialised, kOk, kRecentlyLost, kLost };
const char* toString(TrackingState state);

struct TrackingResult {
  TrackingState state = TrackingState::kNotInitialised;
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();  // world -> camera
  /// Of T_world_camera: [position (m), world-frame rotation error (rad)].
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  bool covariance_ok = false;
  int matches = 0;  // before the last optimisation
  int inliers = 0;
  int reference_keyframe = -1;
  bool needs_keyframe = false;
};

class Tracker {
 public:
  /// Throws std::invalid_argument for bad params.
  Tracker(const SlamParams& params, const RectifiedGeometry& camera);

  /// Tracks `frame` against `map` (which must hold a keyframe). On return frame.points holds
  /// the inlier matches. `rotation_cur_prev`: the camera's rotation R_{c_k c_k-1} from the IMU.
  /// Updates the points' visible / found counters.
  TrackingResult track(Frame& frame, Map& map, const std::optional<Eigen::Matrix3d>& rotation_cur_prev = std::nullopt);

  /// A keyframe `kf` was made (from the frame just tracked, or a new map's first).
  void keyFrameInserted(const Map& map, int kf);
  /// Forget the motion (a new map); the next frame is predicted at the last pose.
  void resetMotion();

  TrackingState state() const { return state_; }

 private:
  std::vector<int> localPoints(const Map& map) const;
  TrackingParams params_;
  RectifiedGeometry camera_;
  double scale_;
  int levels_;
  TrackingState state_ = TrackingState::kNotInitialised;
  Eigen::Isometry3d last_T_cw_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  // T_{c_k c_k-1}
  bool has_velocity_ = false;
  std::int64_t last_ok_stamp_ = 0, last_kf_stamp_ = 0;
  int reference_kf_ = -1, last_kf_ = -1;
};

}  // namespace dronebee::estimation::slam
