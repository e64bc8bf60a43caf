#include "estimation/error_state_ekf.hpp"

#include <algorithm>
#include <cmath>

#include "estimation/imu_propagation.hpp"
#include "estimation/pose_update.hpp"

namespace dronebee::estimation {

const char* toString(EkfHealth health) {
  switch (health) {
    case EkfHealth::kUninitialized:
      return "uninitialized";
    case EkfHealth::kOk:
      return "ok";
    case EkfHealth::kStalePose:
      return "stale_pose";
    case EkfHealth::kDiverged:
      return "diverged";
  }
  return "unknown";
}

ErrorStateEkf::ErrorStateEkf(const EkfConfig& config) : config_(config) {}

FilterPoint ErrorStateEkf::initialPoint(const services::PoseStamped& pose, const Eigen::Vector3d& velocity,
                                        const Eigen::Vector3d& accel_bias, const Eigen::Vector3d& gyro_bias) const {
  FilterPoint p;
  p.x.stamp = pose.stamp;
  p.x.position = pose.pose.position;
  p.x.orientation = pose.pose.orientation.normalized();
  p.x.velocity = velocity;
  p.x.accel_bias = accel_bias;
  p.x.gyro_bias = gyro_bias;
  const auto sq = [](double v) { return v * v; };
  ErrorVector d;
  d << Eigen::Vector3d::Constant(sq(config_.init_position_sigma)),
      Eigen::Vector3d::Constant(sq(config_.init_velocity_sigma)),
      Eigen::Vector3d::Constant(sq(config_.init_attitude_sigma)),
      Eigen::Vector3d::Constant(sq(config_.init_accel_bias_sigma)),
      Eigen::Vector3d::Constant(sq(config_.init_gyro_bias_sigma));
  p.P = d.asDiagonal();
  // Start no less certain than the pose that starts us says we may be.
  for (int i = 0; i < 3; ++i) {
    p.P(kPos + i, kPos + i) = std::min(p.P(kPos + i, kPos + i), pose.covariance(i, i));
    p.P(kAtt + i, kAtt + i) = std::min(p.P(kAtt + i, kAtt + i), pose.covariance(3 + i, 3 + i));
  }
  p.last_accepted_pose = pose.stamp;
  return p;
}

void ErrorStateEkf::initialize(const services::PoseStamped& pose, const Eigen::Vector3d& velocity,
                               const Eigen::Vector3d& accel_bias, const Eigen::Vector3d& gyro_bias) {
  current_ = initialPoint(pose, velocity, accel_bias, gyro_bias);
  timeline_.clear();
  queued_.clear();
  initialized_ = true;
  // The pose may be late: hold the sample in effect at its stamp, replay the newer ones.
  auto newer = early_imu_.begin();
  while (newer != early_imu_.end() && newer->stamp <= pose.stamp) {
    current_.held_imu = *newer++;
    current_.has_imu = true;
  }
  base_ = current_;
  for (; newer != early_imu_.end(); ++newer) {
    Entry e;
    e.imu = *newer;
    apply(e, current_);
    timeline_.push_back(std::move(e));
  }
  early_imu_.clear();
  trimHistory();
}

bool ErrorStateEkf::lost(const FilterPoint& point) const {
  if (!point.x.position.allFinite() || !point.x.velocity.allFinite() || !point.x.orientation.coeffs().allFinite() ||
      !point.P.allFinite()) {
    return true;
  }
  if (point.consecutive_rejections >= config_.divergence_rejections) return true;
  const double max_var = point.P.block<3, 3>(kPos, kPos).diagonal().maxCoeff();
  return max_var > config_.max_position_sigma * config_.max_position_sigma;
}

void ErrorStateEkf::apply(Entry& entry, FilterPoint& point) const {
  if (!entry.is_pose) {
    propagateTo(point, entry.imu.stamp, config_);
    point.held_imu = entry.imu;
    point.has_imu = true;
  } else {
    if (point.has_imu) propagateTo(point, entry.pose.stamp, config_);
    if (config_.reinitialize_when_diverged && lost(point)) {
      // Lost (SLAM relocalised, or we drifted): trust the pose, keep the velocity and biases.
      FilterPoint fresh = initialPoint(entry.pose, point.x.velocity, point.x.accel_bias, point.x.gyro_bias);
      if (!point.x.velocity.allFinite()) fresh.x.velocity.setZero();
      if (!fresh.x.accel_bias.allFinite()) fresh.x.accel_bias.setZero();
      if (!fresh.x.gyro_bias.allFinite()) fresh.x.gyro_bias.setZero();
      fresh.held_imu = point.held_imu;
      fresh.has_imu = point.has_imu;
      point = fresh;
      entry.result = {PoseStatus::kInitialized, 0.0};
    } else {
      const PoseUpdateOutcome o = applyPoseUpdate(point, entry.pose, config_.gate_chi2);
      entry.result = {o.accepted ? PoseStatus::kAccepted : PoseStatus::kRejected, o.mahalanobis2};
    }
  }
  entry.after = point;
}

void ErrorStateEkf::addImu(const services::ImuSample& raw) {
  services::ImuSample s = raw;
  s.accel = config_.imu_to_body * raw.accel;
  s.gyro = config_.imu_to_body * raw.gyro;
  if (has_imu_ && s.stamp <= last_imu_.stamp) {
    ++stats_.imu_dropped;
    return;
  }
  if (has_imu_ && bt::toSeconds(s.stamp - last_imu_.stamp) > config_.max_imu_gap) ++stats_.imu_gaps;
  last_imu_ = s;
  has_imu_ = true;
  ++stats_.imu_samples;
  if (!initialized_) {
    early_imu_.push_back(s);
    while (early_imu_.front().stamp < s.stamp - bt::fromSeconds(config_.history)) {
      early_imu_.pop_front();
    }
    return;
  }
  if (s.stamp <= current_.x.stamp) {
    // Older than the pose that started the filter: it is only the rate to hold from there.
    current_.held_imu = s;
    current_.has_imu = true;
    base_ = current_;
    return;
  }
  while (!queued_.empty() && queued_.front().stamp <= s.stamp) {
    const services::PoseStamped pose = queued_.front();
    queued_.pop_front();
    countPose(insertPose(pose));
  }
  Entry e;
  e.imu = s;
  apply(e, current_);
  timeline_.push_back(std::move(e));
  trimHistory();
}

PoseResult ErrorStateEkf::addPose(const services::PoseStamped& pose) {
  if (!pose.pose.position.allFinite() || !pose.pose.orientation.coeffs().allFinite() ||
      pose.pose.orientation.norm() < 1e-6 || !isValidCovariance(pose.covariance)) {
    ++stats_.poses_invalid;
    return {PoseStatus::kInvalid, 0.0};
  }
  if (!initialized_) {
    initialize(pose);
    return {PoseStatus::kInitialized, 0.0};
  }
  if (pose.stamp > current_.x.stamp) {
    const auto at = std::upper_bound(queued_.begin(), queued_.end(), pose.stamp,
                                     [](bt::Nanoseconds t, const services::PoseStamped& q) { return t < q.stamp; });
    queued_.insert(at, pose);
    return {PoseStatus::kQueued, 0.0};
  }
  const PoseResult result = insertPose(pose);
  countPose(result);
  return result;
}

PoseResult ErrorStateEkf::addSensorPose(const services::PoseStamped& sensor_pose,
                                        const Eigen::Isometry3d& body_to_sensor) {
  return addPose(bodyPoseFromSensor(sensor_pose, body_to_sensor));
}

PoseResult ErrorStateEkf::insertPose(const services::PoseStamped& pose) {
  if (pose.stamp < base_.x.stamp) return {PoseStatus::kTooOld, 0.0};
  const auto at = std::upper_bound(timeline_.begin(), timeline_.end(), pose.stamp,
                                   [this](bt::Nanoseconds t, const Entry& e) { return t < stampOf(e); });
  const std::size_t index = static_cast<std::size_t>(at - timeline_.begin());
  FilterPoint point = index == 0 ? base_ : timeline_[index - 1].after;
  Entry e;
  e.is_pose = true;
  e.pose = pose;
  timeline_.insert(at, std::move(e));
  for (std::size_t j = index; j < timeline_.size(); ++j) apply(timeline_[j], point);
  const std::size_t replayed = timeline_.size() - index - 1;
  if (replayed > 0) ++stats_.poses_late;
  stats_.replayed_steps += replayed;
  current_ = point;
  return timeline_[index].result;
}

void ErrorStateEkf::countPose(const PoseResult& result) {
  switch (result.status) {
    case PoseStatus::kAccepted:
      ++stats_.poses_accepted;
      break;
    case PoseStatus::kRejected:
      ++stats_.poses_rejected;
      break;
    case PoseStatus::kTooOld:
      ++stats_.poses_too_old;
      break;
    case PoseStatus::kInitialized:
      ++stats_.reinitializations;
      break;
    case PoseStatus::kInvalid:
      ++stats_.poses_invalid;
      break;
    case PoseStatus::kQueued:
      break;
  }
}

void ErrorStateEkf::trimHistory() {
  const bt::Nanoseconds oldest = current_.x.stamp - bt::fromSeconds(config_.history);
  while (!timeline_.empty() && stampOf(timeline_.front()) < oldest) {
    base_ = timeline_.front().after;
    timeline_.pop_front();
  }
}

services::VehicleState ErrorStateEkf::state() const {
  services::VehicleState s;
  const NominalState& x = current_.x;
  s.stamp = x.stamp;
  s.pose.position = x.position;
  s.pose.orientation = x.orientation;
  s.velocity = x.velocity;
  if (current_.has_imu) {
    s.angular_velocity = current_.held_imu.gyro - x.gyro_bias;
    s.acceleration = worldAcceleration(x, current_.held_imu, config_.gravity);
  }
  return s;
}

EkfHealth ErrorStateEkf::health(bt::Nanoseconds now) const {
  if (!initialized_) return EkfHealth::kUninitialized;
  if (lost(current_)) return EkfHealth::kDiverged;
  if (now - current_.last_accepted_pose > bt::fromSeconds(config_.stale_pose)) {
    return EkfHealth::kStalePose;
  }
  return EkfHealth::kOk;
}

}  // namespace dronebee::estimation
