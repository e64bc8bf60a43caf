#pragma once
// The set of force vectors the vehicle can actually produce: collective thrust within its
// percent limits and tilt within the autopilot's limit. Both thrust laws keep their state inside
// this set (that is their anti-windup), and the attitude step only ever sees a feasible vector.
#include <Eigen/Core>

#include "services/so3.hpp"

namespace dronebee::control {

struct ForceLimits {
  double thrust_min_percent = 0.0;
  double thrust_max_percent = 100.0;
  double max_tilt = services::degToRad(35.0);  // rad
};

struct LimitedForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // thrust-percent units, world frame
  bool thrust_high = false;
  bool thrust_low = false;
  bool tilt = false;
};

/// Projects a desired force (world frame, in thrust-percent units) onto the feasible set with
/// vertical priority: the vertical component is kept (clipped to the thrust range) and only the
/// horizontal part is shortened, first to the tilt limit, then to the total-thrust limit. Losing
/// altitude near the trellis is worse than losing a little horizontal authority.
LimitedForce limitForce(const Eigen::Vector3d& desired, const ForceLimits& limits);

/// Angle between a force vector and world up (rad); pi/2 for a zero vector.
double tiltOf(const Eigen::Vector3d& force);

}  // namespace dronebee::control
