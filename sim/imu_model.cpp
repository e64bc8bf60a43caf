#include "sim/imu_model.hpp"

#include <cmath>

namespace dronebee::sim {

ImuModel::ImuModel(const description::ImuParams& params, std::size_t rotor_count, std::uint64_t seed)
    : p_(params), rng_(seed, "imu") {
  accel_bias_ = p_.accel_turn_on_bias * rng_.gaussian3();
  gyro_bias_ = p_.gyro_turn_on_bias * rng_.gaussian3();
  for (std::size_t i = 0; i < rotor_count; ++i) {
    vib_axis_accel_.push_back(rng_.gaussian3().normalized());
    vib_axis_gyro_.push_back(rng_.gaussian3().normalized());
  }
}

services::ImuSample ImuModel::sample(bt::Nanoseconds stamp, const Eigen::Vector3d& specific_force,
                                     const Eigen::Vector3d& rate, const std::vector<double>& rotor_phase,
                                     const std::vector<double>& rotor_speed_ratio) {
  const double dt = 1.0 / p_.rate_hz;
  accel_bias_ += p_.accel_random_walk * std::sqrt(dt) * rng_.gaussian3();
  gyro_bias_ += p_.gyro_random_walk * std::sqrt(dt) * rng_.gaussian3();
  Eigen::Vector3d vib_a = Eigen::Vector3d::Zero(), vib_g = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < rotor_phase.size() && i < vib_axis_accel_.size(); ++i) {
    const double amp = rotor_speed_ratio[i] * rotor_speed_ratio[i] * std::sin(rotor_phase[i]);
    vib_a += p_.vibration_accel * amp * vib_axis_accel_[i];
    vib_g += p_.vibration_gyro * amp * vib_axis_gyro_[i];
  }
  const double sq = std::sqrt(p_.rate_hz);
  services::ImuSample s;
  s.stamp = stamp;
  s.accel = specific_force + accel_bias_ + vib_a + p_.accel_noise_density * sq * rng_.gaussian3();
  s.gyro = rate + gyro_bias_ + vib_g + p_.gyro_noise_density * sq * rng_.gaussian3();
  s.accel = s.accel.cwiseMax(-p_.accel_range).cwiseMin(p_.accel_range);
  s.gyro = s.gyro.cwiseMax(-p_.gyro_range).cwiseMin(p_.gyro_range);
  return s;
}

}  // namespace dronebee::sim
