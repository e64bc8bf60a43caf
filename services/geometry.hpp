#pragma once
// Value types shared by every service contract. World frame ENU fixed at take-off, body frame FLU,
// SI units, Hamilton quaternions (see ARCHITECTURE.md, Conventions).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bt_core/clock.hpp"

namespace dronebee::services {

using bt::Nanoseconds;

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
};

struct PoseStamped {
  Nanoseconds stamp = 0;
  Pose pose;
  /// Covariance of [position (m), rotation error (rad, world-frame small angle)].
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
};

/// Full kinematic state as the estimator (or ground truth) reports it.
struct VehicleState {
  Nanoseconds stamp = 0;
  Pose pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s, world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, body
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();      // m/s^2, world, gravity-free
};

/// Yaw angle (rad) of a body->world rotation, ZYX convention.
inline double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

}  // namespace dronebee::services
