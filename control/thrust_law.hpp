#pragma once
// What a thrust law sees and produces, so the flight controller can fly TMAF or the DA-style
// baseline behind one interface (the experiments compare them on identical runs).
#include <cmath>

#include <Eigen/Core>

#include "control/force_limits.hpp"

namespace dronebee::control {

struct ThrustLawInput {
  Eigen::Vector3d accel_desired = Eigen::Vector3d::Zero();   // a*, m/s^2, world, gravity-free
  Eigen::Vector3d accel_measured = Eigen::Vector3d::Zero();  // a, m/s^2, world, gravity-free
  double dt = 0.0;                                           // s since the previous step
  bool on_ground = false;  // ground contact: the measured acceleration says nothing about thrust
};

/// A step with no elapsed time or a non-finite input carries no information: laws hold instead.
inline bool isUsable(const ThrustLawInput& in) {
  return in.dt > 0.0 && std::isfinite(in.dt) && in.accel_desired.allFinite() && in.accel_measured.allFinite();
}

class ThrustLaw {
 public:
  virtual ~ThrustLaw() = default;
  /// Restarts from a force (world frame, thrust-percent units), normally the hover estimate.
  virtual void reset(const Eigen::Vector3d& force_percent) = 0;
  /// One control step: the desired force (world, thrust-percent units), already feasible, and
  /// which limits the law's unconstrained step ran into.
  virtual LimitedForce update(const ThrustLawInput& input) = 0;
  virtual const char* name() const = 0;
};

}  // namespace dronebee::control
