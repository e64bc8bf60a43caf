#pragma once
// Error-state EKF of position, velocity, attitude and the two IMU biases (ekf_state.hpp):
// propagated at the IMU rate, corrected by any 6-DoF pose with covariance (today the
// simulator's SLAM-like pose sensor, later the stereo SLAM). It keeps a short timeline of IMU
// samples and poses with the filter state after each, so a pose that arrives late (SLAM latency)
// is inserted at its own stamp and everything after it is replayed. Deterministic: the same
// inputs in the same order give the same outputs bit for bit.
#include <cstdint>
#include <deque>

#include <Eigen/Geometry>

#include "estimation/ekf_config.hpp"
#include "estimation/ekf_state.hpp"
#include "services/geometry.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::estimation {

enum class EkfHealth {
  kUninitialized,  // no pose yet
  kOk,
  kStalePose,  // IMU only for longer than config.stale_pose: drifting
  kDiverged,   // non-finite, covariance blown up, or poses gated out again and again
};

const char* toString(EkfHealth health);

enum class PoseStatus {
  kAccepted,
  kRejected,     // failed the chi-square gate
  kQueued,       // newer than the newest IMU sample: applied when the IMU catches up
  kTooOld,       // older than the kept history
  kInvalid,      // non-finite pose or covariance not positive definite
  kInitialized,  // started (or restarted) the filter
};

struct PoseResult {
  PoseStatus status = PoseStatus::kInvalid;
  double mahalanobis2 = 0.0;
};

struct EkfStats {
  std::uint64_t imu_samples = 0;
  std::uint64_t imu_dropped = 0;     // out of order
  std::uint64_t imu_gaps = 0;        // longer than config.max_imu_gap
  std::uint64_t poses_accepted = 0;  // counts each pose's final decision once
  std::uint64_t poses_rejected = 0;
  std::uint64_t poses_late = 0;  // inserted into the past and replayed
  std::uint64_t poses_too_old = 0;
  std::uint64_t poses_invalid = 0;
  std::uint64_t replayed_steps = 0;
  std::uint64_t reinitializations = 0;
};

class ErrorStateEkf {
 public:
  explicit ErrorStateEkf(const EkfConfig& config);

  /// Starts the filter at a pose (velocity and biases given or zero) and replays the IMU samples
  /// newer than it that arrived before. Normally the first pose does this by itself.
  void initialize(const services::PoseStamped& pose, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                  const Eigen::Vector3d& accel_bias = Eigen::Vector3d::Zero(),
                  const Eigen::Vector3d& gyro_bias = Eigen::Vector3d::Zero());

  /// An IMU sample in the IMU frame (rotated to the body by config.imu_to_body). In time order.
  void addImu(const services::ImuSample& sample);

  /// A measured body pose with covariance ([position, world-frame rotation error]).
  PoseResult addPose(const services::PoseStamped& pose);
  /// A measured pose of a sensor frame S mounted at T_B_S = `body_to_sensor` (e.g. a camera).
  PoseResult addSensorPose(const services::PoseStamped& sensor_pose, const Eigen::Isometry3d& body_to_sensor);

  bool initialized() const { return initialized_; }
  /// The estimate at the newest IMU sample: pose, velocity, body rates (bias-corrected) and the
  /// gravity-free world acceleration the thrust laws feed back.
  services::VehicleState state() const;
  const NominalState& nominal() const { return current_.x; }
  const Covariance& covariance() const { return current_.P; }
  /// Health at `now` (stamps of the same clock as the measurements).
  EkfHealth health(bt::Nanoseconds now) const;
  /// Health at the newest IMU sample.
  EkfHealth health() const { return health(current_.x.stamp); }
  const EkfStats& stats() const { return stats_; }
  const EkfConfig& config() const { return config_; }

 private:
  struct Entry {
    bool is_pose = false;
    services::ImuSample imu;
    services::PoseStamped pose;
    FilterPoint after;
    PoseResult result;
  };

  bt::Nanoseconds stampOf(const Entry& e) const { return e.is_pose ? e.pose.stamp : e.imu.stamp; }
  /// Applies one timeline entry to `point` and stores the result in the entry.
  void apply(Entry& entry, FilterPoint& point) const;
  PoseResult insertPose(const services::PoseStamped& pose);
  void countPose(const PoseResult& result);
  void trimHistory();
  bool lost(const FilterPoint& point) const;
  FilterPoint initialPoint(const services::PoseStamped& pose, const Eigen::Vector3d& velocity,
                           const Eigen::Vector3d& accel_bias, const Eigen::Vector3d& gyro_bias) const;

  EkfConfig config_;
  bool initialized_ = false;
  services::ImuSample last_imu_;  // newest sample, body frame
  bool has_imu_ = false;
  std::deque<services::ImuSample> early_imu_;  // before initialisation, `history` long
  FilterPoint base_;                           // the filter just before timeline_.front()
  FilterPoint current_;                        // the filter after timeline_.back()
  std::deque<Entry> timeline_;
  std::deque<services::PoseStamped> queued_;  // poses newer than the newest IMU sample
  EkfStats stats_;
};

}  // namespace dronebee::estimation
