#include "control/lee_attitude.hpp"

#include <algorithm>
#include <cmath>

#include "services/so3.hpp"

namespace dronebee::control {

DesiredRotation desiredRotation(const Eigen::Vector3d& force, double yaw, const Eigen::Vector3d& previous_b1,
                                double guard_angle) {
  DesiredRotation out;
  const double n = force.norm();
  const Eigen::Vector3d b3 = n > 1e-9 ? Eigen::Vector3d(force / n) : Eigen::Vector3d::UnitZ();
  const double min_sin = std::sin(guard_angle);

  Eigen::Vector3d b1c(std::cos(yaw), std::sin(yaw), 0.0);
  Eigen::Vector3d b2 = b3.cross(b1c);
  if (b2.norm() < min_sin) {
    out.singular = true;
    // Fall back on a heading that is certainly not along b3: the last good b1d, else world x/y.
    for (const Eigen::Vector3d& candidate :
         {previous_b1, Eigen::Vector3d(Eigen::Vector3d::UnitX()), Eigen::Vector3d(Eigen::Vector3d::UnitY())}) {
      b2 = b3.cross(candidate);
      if (b2.norm() >= min_sin) break;
    }
  }
  b2.normalize();
  const Eigen::Vector3d b1 = b2.cross(b3);
  out.rotation.col(0) = b1;
  out.rotation.col(1) = b2;
  out.rotation.col(2) = b3;
  return out;
}

Eigen::Vector3d attitudeError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& actual) {
  return 0.5 * services::vee(desired.transpose() * actual - actual.transpose() * desired);
}

double attitudeErrorFunction(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& actual) {
  return 0.5 * (3.0 - (desired.transpose() * actual).trace());
}

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

services::AttitudeCommand toAttitudeCommand(const Eigen::Matrix3d& desired, double thrust_percent,
                                            bt::Nanoseconds stamp) {
  const Eigen::Vector3d rpy = rollPitchYaw(desired);
  services::AttitudeCommand cmd;
  cmd.stamp = stamp;
  cmd.roll = rpy.x();
  cmd.pitch = rpy.y();
  cmd.yaw = rpy.z();
  cmd.yaw_mode = services::YawMode::kAngle;
  cmd.thrust_percent = std::clamp(thrust_percent, 0.0, 100.0);
  return cmd;
}

}  // namespace dronebee::control
