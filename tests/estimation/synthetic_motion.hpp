#pragma once
// Synthetic trajectories with exact derivatives, and the IMU and pose measurements they imply
// with known noise, for EKF tests. Seeded; nothing random by default.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "services/geometry.hpp"
#include "services/sensor_data.hpp"
#include "services/so3.hpp"

namespace dronebee::estimation::testing {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

struct MotionSample {
  Eigen::Vector3d position, velocity, acceleration;  // world
  Eigen::Quaterniond orientation;                    // body -> world
  Eigen::Vector3d angular_velocity;                  // body
};

/// Straight line at constant velocity, constant (tilted, yawed) attitude.
inline MotionSample constantVelocity(double t) {
  MotionSample m;
  m.velocity = Eigen::Vector3d(0.6, -0.3, 0.1);
  m.position = Eigen::Vector3d(1.0, 2.0, 1.0) + m.velocity * t;
  m.acceleration.setZero();
  m.orientation = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX());
  m.angular_velocity.setZero();
  return m;
}

/// Level circle of radius 2 m at 0.5 rad/s, nose along the velocity (a constant turn).
inline MotionSample constantTurn(double t) {
  const double r = 2.0, w = 0.5;
  MotionSample m;
  const double c = std::cos(w * t), s = std::sin(w * t);
  m.position = Eigen::Vector3d(r * c, r * s, 1.5);
  m.velocity = Eigen::Vector3d(-r * w * s, r * w * c, 0.0);
  m.acceleration = Eigen::Vector3d(-r * w * w * c, -r * w * w * s, 0.0);
  m.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(w * t + 0.5 * services::kPi, Eigen::Vector3d::UnitZ()));
  m.angular_velocity = Eigen::Vector3d(0.0, 0.0, w);
  return m;
}

struct NoiseModel {
  double accel_density = 2.0e-3;  // m/s^2/sqrt(Hz)
  double gyro_density = 1.7e-4;   // rad/s/sqrt(Hz)
  double imu_rate = 400.0;
  double pose_rate = 30.0;
  double pose_position_sigma = 0.01;    // m
  double pose_attitude_sigma = 0.0087;  // rad
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
};

class MeasurementSource {
 public:
  MeasurementSource(const NoiseModel& noise, unsigned seed) : noise_(noise), rng_(seed) {}

  template <typename Motion>
  services::ImuSample imu(Motion motion, bt::Nanoseconds stamp) {
    const MotionSample m = motion(bt::toSeconds(stamp));
    const double sqrt_rate = std::sqrt(noise_.imu_rate);
    services::ImuSample s;
    s.stamp = stamp;
    s.accel = m.orientation.conjugate() * (m.acceleration - kGravity) + noise_.accel_bias +
              gauss3() * noise_.accel_density * sqrt_rate;
    s.gyro = m.angular_velocity + noise_.gyro_bias + gauss3() * noise_.gyro_density * sqrt_rate;
    return s;
  }

  template <typename Motion>
  services::PoseStamped pose(Motion motion, bt::Nanoseconds stamp) {
    const MotionSample m = motion(bt::toSeconds(stamp));
    services::PoseStamped p;
    p.stamp = stamp;
    p.pose.position = m.position + gauss3() * noise_.pose_position_sigma;
    p.pose.orientation = services::expMap(gauss3() * noise_.pose_attitude_sigma) * m.orientation;
    p.covariance.setZero();
    p.covariance.diagonal() << Eigen::Vector3d::Constant(std::pow(noise_.pose_position_sigma, 2)),
        Eigen::Vector3d::Constant(std::pow(noise_.pose_attitude_sigma, 2));
    return p;
  }

  const NoiseModel& noise() const { return noise_; }

 private:
  Eigen::Vector3d gauss3() { return {normal_(rng_), normal_(rng_), normal_(rng_)}; }

  NoiseModel noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace dronebee::estimation::testing
