#pragma once
// The error-state EKF's nominal state and its 15-dimensional error state
//   dx = [dp (m), dv (m/s), dtheta (rad), dba (m/s^2), dbg (rad/s)],
// with the attitude error in the world frame: R_true = Exp(dtheta) R. A world-frame error is
// what services::PoseStamped's covariance describes, so pose updates need no frame change.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bt_core/clock.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::estimation {

constexpr int kErrorDim = 15;
constexpr int kPos = 0;
constexpr int kVel = 3;
constexpr int kAtt = 6;
constexpr int kAccBias = 9;
constexpr int kGyroBias = 12;

using Covariance = Eigen::Matrix<double, kErrorDim, kErrorDim>;
using ErrorVector = Eigen::Matrix<double, kErrorDim, 1>;

struct NominalState {
  bt::Nanoseconds stamp = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // m/s, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();             // m/s^2, body
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();              // rad/s, body
};

/// Everything the filter needs to continue from a point in time: the state, its covariance and
/// the IMU sample held (zero-order) until the next one arrives.
struct FilterPoint {
  NominalState x;
  Covariance P = Covariance::Identity();
  services::ImuSample held_imu;
  bool has_imu = false;
  // Bookkeeping that replay must reproduce exactly, so it travels with the state.
  bt::Nanoseconds last_accepted_pose = 0;
  int consecutive_rejections = 0;
};

}  // namespace dronebee::estimation
