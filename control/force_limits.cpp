#include "control/force_limits.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::control {

LimitedForce limitForce(const Eigen::Vector3d& desired, const ForceLimits& limits) {
  LimitedForce out;
  double fz = desired.z();
  if (fz > limits.thrust_max_percent) {
    fz = limits.thrust_max_percent;
    out.thrust_high = true;
  } else if (fz < limits.thrust_min_percent) {
    fz = limits.thrust_min_percent;
    out.thrust_low = true;
  }
  Eigen::Vector2d horizontal = desired.head<2>();
  const double h = horizontal.norm();
  // A non-positive vertical component leaves no tilt authority at all.
  double h_max = std::max(0.0, fz) * std::tan(limits.max_tilt);
  if (h > h_max) out.tilt = true;
  const double total_room = limits.thrust_max_percent * limits.thrust_max_percent - fz * fz;
  const double h_room = std::sqrt(std::max(0.0, total_room));
  if (h_room < h_max && h > h_room) out.thrust_high = true;
  h_max = std::min(h_max, h_room);
  if (h > h_max) horizontal *= (h > 0.0 ? h_max / h : 0.0);
  out.force = Eigen::Vector3d(horizontal.x(), horizontal.y(), fz);
  return out;
}

double tiltOf(const Eigen::Vector3d& force) {
  const double n = force.norm();
  if (n <= 0.0) return 0.5 * services::kPi;
  return std::acos(std::clamp(force.z() / n, -1.0, 1.0));
}

}  // namespace dronebee::control
