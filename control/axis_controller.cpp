#include "control/axis_controller.hpp"

#include <algorithm>
#include <cmath>

#include "services/so3.hpp"

namespace dronebee::control {

double AxisController::referenceVelocity(const services::AxisSetpoint& setpoint, double position) const {
  const double v = setpoint.mode == services::AxisMode::kPosition
                       ? setpoint.velocity + gains_.kp * (setpoint.position - position)
                       : setpoint.velocity;
  return std::clamp(v, -gains_.max_velocity, gains_.max_velocity);
}

double AxisController::update(const services::AxisSetpoint& setpoint, double position, double velocity, double dt) {
  const double reference = referenceVelocity(setpoint, position);
  if (!started_) {
    started_ = true;
    bump_ = 0.0;
  } else if (setpoint.mode != mode_) {
    // Carry the old mode's total reference across the switch.
    bump_ = (last_reference_ + bump_) - reference;
  } else if (dt > 0.0 && gains_.bumpless_tau > 0.0) {
    bump_ *= std::exp(-dt / gains_.bumpless_tau);
  } else if (gains_.bumpless_tau <= 0.0) {
    bump_ = 0.0;
  }
  mode_ = setpoint.mode;
  last_reference_ = reference;
  return setpoint.acceleration + gains_.kv * (reference + bump_ - velocity);
}

void AxisController::reset() {
  started_ = false;
  bump_ = 0.0;
}

double YawReference::update(const services::AxisSetpoint& setpoint, double dt) {
  if (setpoint.mode == services::AxisMode::kPosition) {
    yaw_ = services::wrapAngle(setpoint.position);
  } else if (dt > 0.0) {
    yaw_ = services::wrapAngle(yaw_ + std::clamp(setpoint.velocity, -max_rate_, max_rate_) * dt);
  }
  return yaw_;
}

}  // namespace dronebee::control
