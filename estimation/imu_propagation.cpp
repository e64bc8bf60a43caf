#include "estimation/imu_propagation.hpp"

#include "services/so3.hpp"

namespace dronebee::estimation {

Eigen::Vector3d worldAcceleration(const NominalState& x, const services::ImuSample& imu,
                                  const Eigen::Vector3d& gravity) {
  return x.orientation * (imu.accel - x.accel_bias) + gravity;
}

void propagateTo(FilterPoint& point, bt::Nanoseconds stamp, const EkfConfig& config) {
  NominalState& x = point.x;
  if (stamp <= x.stamp) return;
  const double dt = bt::toSeconds(stamp - x.stamp);
  x.stamp = stamp;
  const Eigen::Matrix3d r = x.orientation.toRotationMatrix();
  const Eigen::Vector3d specific_force = point.held_imu.accel - x.accel_bias;
  const Eigen::Vector3d omega = point.held_imu.gyro - x.gyro_bias;
  const Eigen::Vector3d a = r * specific_force + config.gravity;

  x.position += x.velocity * dt + 0.5 * a * dt * dt;
  x.velocity += a * dt;
  x.orientation = (x.orientation * services::expMap(omega * dt)).normalized();

  // Phi = I + A dt; only the non-zero blocks of A are applied, which keeps a step to a few
  // microseconds (the update runs at IMU rate and again for every replayed sample).
  Covariance phi = Covariance::Identity();
  phi.block<3, 3>(kPos, kVel) = Eigen::Matrix3d::Identity() * dt;
  phi.block<3, 3>(kVel, kAtt) = -services::skew(r * specific_force) * dt;
  phi.block<3, 3>(kVel, kAccBias) = -r * dt;
  phi.block<3, 3>(kAtt, kGyroBias) = -r * dt;
  // Second-order term of the position row: position feels the attitude and bias errors too.
  phi.block<3, 3>(kPos, kAtt) = 0.5 * phi.block<3, 3>(kVel, kAtt) * dt;
  phi.block<3, 3>(kPos, kAccBias) = 0.5 * phi.block<3, 3>(kVel, kAccBias) * dt;

  Covariance& p = point.P;
  p = phi * p * phi.transpose();
  // Discrete noise of continuous white densities: sigma^2 * dt per step. R preserves isotropy.
  const auto sq = [](double v) { return v * v; };
  p.block<3, 3>(kVel, kVel).diagonal().array() += sq(config.accel_noise_density) * dt;
  p.block<3, 3>(kAtt, kAtt).diagonal().array() += sq(config.gyro_noise_density) * dt;
  p.block<3, 3>(kAccBias, kAccBias).diagonal().array() += sq(config.accel_random_walk) * dt;
  p.block<3, 3>(kGyroBias, kGyroBias).diagonal().array() += sq(config.gyro_random_walk) * dt;
  p = 0.5 * (p + p.transpose()).eval();
}

}  // namespace dronebee::estimation
