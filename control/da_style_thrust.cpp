#include "control/da_style_thrust.hpp"

#include <cmath>

namespace dronebee::control {

DaStyleThrust::DaStyleThrust(const DaStyleParams& params) : params_(params) {}

Eigen::Vector3d DaStyleThrust::feedForward(const Eigen::Vector3d& accel_reference) const {
  return params_.mass_estimate * (accel_reference - params_.gravity);
}

void DaStyleThrust::reset(const Eigen::Vector3d& force_percent) {
  force_ = limitForce(force_percent, params_.limits).force;
  const Eigen::Vector3d newtons = force_ * params_.newtons_per_percent;
  integral_ = (newtons - feedForward(Eigen::Vector3d::Zero())) / params_.k_a;
}

LimitedForce DaStyleThrust::update(const ThrustLawInput& input) {
  if (!isUsable(input)) return {force_};  // hold the last thrust
  const Eigen::Vector3d error = input.accel_desired - input.accel_measured;
  const auto toPercent = [&](const Eigen::Vector3d& integral) {
    Eigen::Vector3d f = (feedForward(input.accel_desired) + params_.k_a * integral) / params_.newtons_per_percent;
    if (input.on_ground) f.head<2>().setZero();  // no tilting while the ground holds us
    return f;
  };
  const auto clipDistance = [&](const Eigen::Vector3d& integral) {
    const Eigen::Vector3d f = toPercent(integral);
    return (f - limitForce(f, params_.limits).force).norm();
  };
  // On the ground the ground, not the thrust, sets the acceleration: do not integrate. Elsewhere
  // integrate conditionally: a step that drives the output further outside the feasible set is
  // dropped (anti-windup at the thrust and tilt limits).
  const Eigen::Vector3d candidate = integral_ + error * input.dt;
  if (!input.on_ground && clipDistance(candidate) <= clipDistance(integral_) + 1e-12) {
    integral_ = candidate;
  }
  // Flags say what the law asked for; the force is what it may have.
  LimitedForce limited = limitForce(toPercent(candidate), params_.limits);
  limited.force = limitForce(toPercent(integral_), params_.limits).force;
  force_ = limited.force;
  return limited;
}

}  // namespace dronebee::control
