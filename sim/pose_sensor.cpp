#include "sim/pose_sensor.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::sim {

SlamLikePoseSensor::SlamLikePoseSensor(const description::PoseSensorParams& params, std::uint64_t seed)
    : p_(params), rng_(seed, "pose_sensor") {}

void SlamLikePoseSensor::capture(bt::Nanoseconds stamp, const services::Pose& truth) {
  const double dt = last_capture_ < 0 ? 0.0 : bt::toSeconds(stamp - last_capture_);
  last_capture_ = stamp;
  drift_ += p_.drift_random_walk * std::sqrt(dt) * rng_.gaussian3();
  if (stamp < dropout_until_) return;
  // Outages begin as a Poisson process of rate dropout_rate.
  if (dt > 0 && rng_.chance(1.0 - std::exp(-p_.dropout_rate * dt))) {
    dropout_until_ = stamp + bt::fromSeconds(rng_.uniform(p_.dropout_min, p_.dropout_max));
    return;
  }
  services::PoseStamped out;
  out.stamp = stamp;
  out.pose.position = truth.position + drift_ + p_.position_noise * rng_.gaussian3();
  const Eigen::Vector3d rot_err = p_.attitude_noise * rng_.gaussian3();
  // World-frame small-angle error, matching PoseStamped's covariance convention.
  const double angle = rot_err.norm();
  const Eigen::Quaterniond dq =
      angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rot_err / angle)) : Eigen::Quaterniond::Identity();
  out.pose.orientation = (dq * truth.orientation).normalized();
  out.covariance.setZero();
  out.covariance.topLeftCorner<3, 3>().diagonal().setConstant(p_.position_noise * p_.position_noise);
  out.covariance.bottomRightCorner<3, 3>().diagonal().setConstant(p_.attitude_noise * p_.attitude_noise);
  const bt::Nanoseconds latency = bt::fromSeconds(rng_.uniform(p_.latency_min, p_.latency_max));
  // A SLAM thread finishes frames in order.
  const bt::Nanoseconds at = std::max(stamp + latency, last_delivery_);
  last_delivery_ = at;
  pending_.push_back({at, out});
}

std::vector<services::PoseStamped> SlamLikePoseSensor::deliver(bt::Nanoseconds now) {
  std::vector<services::PoseStamped> out;
  while (!pending_.empty() && pending_.front().deliver_at <= now) {
    out.push_back(pending_.front().pose);
    pending_.pop_front();
  }
  return out;
}

}  // namespace dronebee::sim
