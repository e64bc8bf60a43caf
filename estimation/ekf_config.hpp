#pragma once
// Noise, initial uncertainty, buffering, gating and health thresholds of the EKF (YAML in
// configs/estimation/).
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dronebee::estimation {

struct EkfConfig {
  // IMU noise as continuous-time densities (the datasheet / Kalibr convention).
  double accel_noise_density = 2.0e-3;                         // m/s^2/sqrt(Hz)
  double gyro_noise_density = 1.7e-4;                          // rad/s/sqrt(Hz)
  double accel_random_walk = 3.0e-3;                           // m/s^3/sqrt(Hz)
  double gyro_random_walk = 2.0e-5;                            // rad/s^2/sqrt(Hz)
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // m/s^2, world (ENU: down)
  /// Rotation from the IMU frame to the body frame (FLU). Samples are rotated on arrival; the
  /// lever arm is neglected, so keep the IMU near the centre of mass.
  Eigen::Quaterniond imu_to_body = Eigen::Quaterniond::Identity();

  // Initial standard deviations when the first pose initialises the filter.
  double init_position_sigma = 0.05;   // m
  double init_velocity_sigma = 0.5;    // m/s
  double init_attitude_sigma = 0.05;   // rad
  double init_accel_bias_sigma = 0.2;  // m/s^2
  double init_gyro_bias_sigma = 0.05;  // rad/s

  double history = 0.5;                    // s of IMU and pose history kept for late measurements
  double gate_chi2 = 22.46;                // 6-DoF Mahalanobis gate (chi-square, p = 0.999); <= 0 disables
  int divergence_rejections = 15;          // consecutive gated-out poses that mean the filter is lost
  double max_position_sigma = 2.0;         // m: beyond it the filter counts as diverged
  double stale_pose = 0.5;                 // s without an accepted pose: stale
  double max_imu_gap = 0.1;                // s: longer gaps are propagated but counted
  bool reinitialize_when_diverged = true;  // a diverged filter restarts from the next pose
};

/// Reads a YAML file (keys as in configs/estimation/ekf.yaml); missing keys keep defaults.
EkfConfig loadEkfConfig(const std::string& path);

}  // namespace dronebee::estimation
