#include "sim/stick_motion.hpp"

#include <cmath>

namespace dronebee::sim {

namespace {
// Phase in periods since the start, or a negative value when the stick is at rest.
double phase(const StickMotion& m, bt::Nanoseconds t) {
  if (t < m.start || !(m.period > 0)) return -1.0;
  const double cycles = bt::toSeconds(t - m.start) / m.period;
  if (m.cycles > 0 && cycles >= m.cycles) return -1.0;
  return cycles;
}
}  // namespace

Eigen::Vector3d StickMotion::offset(bt::Nanoseconds t) const {
  const double p = phase(*this, t);
  if (p < 0) return Eigen::Vector3d::Zero();
  if (shape == StickShape::kSine) return amplitude * std::sin(2.0 * M_PI * p);
  return (p - std::floor(p) < 0.5 ? 1.0 : -1.0) * amplitude;
}

Eigen::Vector3d StickMotion::velocity(bt::Nanoseconds t) const {
  const double p = phase(*this, t);
  if (p < 0 || shape == StickShape::kSteps) return Eigen::Vector3d::Zero();
  return amplitude * (2.0 * M_PI / period) * std::cos(2.0 * M_PI * p);
}

}  // namespace dronebee::sim
