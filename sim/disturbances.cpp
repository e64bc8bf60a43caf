#include "sim/disturbances.hpp"

#include <cmath>

namespace dronebee::sim {

Eigen::Vector3d pulseForce(const ForcePulse& pulse, bt::Nanoseconds t) {
  const double tau = bt::toSeconds(t - pulse.start);
  if (tau < 0.0 || tau >= pulse.duration || pulse.direction.norm() == 0.0) {
    return Eigen::Vector3d::Zero();
  }
  double shape = 1.0;
  const double x = tau / pulse.duration;
  switch (pulse.shape) {
    case PulseShape::kRectangle:
      shape = 1.0;
      break;
    case PulseShape::kHalfSine:
      shape = std::sin(M_PI * x);
      break;
    case PulseShape::kTriangle:
      shape = 1.0 - std::abs(2.0 * x - 1.0);
      break;
  }
  return pulse.magnitude * shape * pulse.direction.normalized();
}

Eigen::Vector3d PulseSchedule::force(bt::Nanoseconds t) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const ForcePulse& p : pulses_) f += pulseForce(p, t);
  return f;
}

}  // namespace dronebee::sim
