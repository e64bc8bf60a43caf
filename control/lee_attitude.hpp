#pragma once
// Lee, Leok & McClamroch (CDC 2010) geometric step from a desired force vector and a heading to
// the desired rotation, its attitude error, and the conversion to the DJI-style command
// {roll, pitch, yaw, thrust %} that the autopilot accepts (ZYX Euler angles, FLU body, ENU world).
#include <Eigen/Core>

#include "services/attitude_command.hpp"

namespace dronebee::control {

struct DesiredRotation {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body -> world
  /// The heading lay (nearly) along the thrust axis, so the previous desired b1 was used instead.
  bool singular = false;
};

/// R_d = [b1d, b2d, b3d] with b3d = force/|force| (world up for a zero force),
/// b2d = b3d x b1c / |b3d x b1c|, b1c = (cos yaw, sin yaw, 0), b1d = b2d x b3d.
/// When |b3d x b1c| < sin(guard_angle) the heading is undefined; `previous_b1` (the last good
/// b1d) takes b1c's place, and if that too is degenerate, world x or y.
DesiredRotation desiredRotation(const Eigen::Vector3d& force, double yaw,
                                const Eigen::Vector3d& previous_b1 = Eigen::Vector3d::UnitX(),
                                double guard_angle = 0.017);

/// e_R = 1/2 vee(R_d^T R - R^T R_d): body-frame attitude error, zero at R = R_d. It is also zero
/// at a 180-degree error (a known blind spot), which attitudeErrorFunction() does see.
Eigen::Vector3d attitudeError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& actual);

/// Psi = 1/2 tr(I - R_d^T R), in [0, 2]; 2 exactly at a 180-degree error.
double attitudeErrorFunction(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& actual);

/// ZYX Euler angles (roll, pitch, yaw) of a rotation, pitch in [-pi/2, pi/2].
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& rotation);

/// The autopilot command for a desired rotation and a collective thrust (clamped to 0-100 %).
services::AttitudeCommand toAttitudeCommand(const Eigen::Matrix3d& desired, double thrust_percent,
                                            bt::Nanoseconds stamp);

}  // namespace dronebee::control
