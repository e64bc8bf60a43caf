#pragma once
// One translational axis of the outer loop, in position or velocity mode:
//   position: v_ref = v_ff + kp (p_sp - p), clipped to +-max_velocity
//   velocity: v_ref = v_sp, clipped to +-max_velocity
//   a* = a_ff + kv (v_ref + v_bump - v)
// Switching mode would step v_ref; v_bump absorbs that step at the switch and bleeds off with
// time constant `bumpless_tau`, so a* stays continuous (bumpless transfer). No integrator here:
// the thrust laws integrate the acceleration error, which removes steady offsets already.
#include "services/flight_control.hpp"

namespace dronebee::control {

struct AxisGains {
  double kp = 1.2;            // 1/s
  double kv = 2.5;            // 1/s
  double max_velocity = 1.0;  // m/s
  double bumpless_tau = 0.5;  // s
};

class AxisController {
 public:
  explicit AxisController(const AxisGains& gains = {}) : gains_(gains) {}

  /// Commanded acceleration (m/s^2). `dt` (s) only ages the bump offset.
  double update(const services::AxisSetpoint& setpoint, double position, double velocity, double dt);
  /// Forgets the mode history (next update starts without bump compensation).
  void reset();

  const AxisGains& gains() const { return gains_; }
  double velocityReference() const { return last_reference_; }

 private:
  double referenceVelocity(const services::AxisSetpoint& setpoint, double position) const;

  AxisGains gains_;
  bool started_ = false;
  services::AxisMode mode_ = services::AxisMode::kPosition;
  double bump_ = 0.0;
  double last_reference_ = 0.0;
};

/// Yaw axis: position mode holds the angle, velocity mode integrates a reference at the given
/// rate (rad/s, clipped), starting from where the reference was, so switching never jumps.
class YawReference {
 public:
  explicit YawReference(double max_rate) : max_rate_(max_rate) {}
  double update(const services::AxisSetpoint& setpoint, double dt);
  void reset(double yaw) { yaw_ = yaw; }
  double value() const { return yaw_; }

 private:
  double max_rate_;
  double yaw_ = 0.0;
};

}  // namespace dronebee::control
