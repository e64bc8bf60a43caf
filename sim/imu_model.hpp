#pragma once
// MEMS IMU (DJI FC / MPU-6000 class): true specific force and rate at the IMU, plus a turn-on bias
// drawn once, a bias random walk, white noise (discrete sigma = density x sqrt(rate)), once-per-
// revolution vibration from each rotor's imbalance (amplitude ~ speed^2, fixed random axis), and
// range saturation.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "description/sensor_params.hpp"
#include "services/sensor_data.hpp"
#include "sim/random.hpp"

namespace dronebee::sim {

class ImuModel {
 public:
  ImuModel(const description::ImuParams& params, std::size_t rotor_count, std::uint64_t seed);

  /// `rotor_phase` (rad) and `rotor_speed_ratio` (speed / max speed) describe the vibration source.
  services::ImuSample sample(bt::Nanoseconds stamp, const Eigen::Vector3d& specific_force, const Eigen::Vector3d& rate,
                             const std::vector<double>& rotor_phase, const std::vector<double>& rotor_speed_ratio);
  const Eigen::Vector3d& accelBias() const { return accel_bias_; }
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  double period() const { return 1.0 / p_.rate_hz; }

 private:
  description::ImuParams p_;
  Rng rng_;
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
  std::vector<Eigen::Vector3d> vib_axis_accel_;
  std::vector<Eigen::Vector3d> vib_axis_gyro_;
};

}  // namespace dronebee::sim
