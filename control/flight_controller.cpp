#include "control/flight_controller.hpp"

#include <algorithm>
#include <cmath>

#include "control/lee_attitude.hpp"
#include "services/so3.hpp"

namespace dronebee::control {

using services::AxisMode;
using services::AxisSetpoint;
using services::FlightCommandResult;
using services::FlightPhase;
using services::FlightSetpoint;

namespace {

constexpr double kStillSpeed = 0.05;  // m/s: below this a goTo() starts its line from rest

std::unique_ptr<ThrustLaw> makeThrustLaw(const FlightControllerConfig& config) {
  if (config.thrust_law == ThrustLawKind::kDaStyle) {
    return std::make_unique<DaStyleThrust>(config.da_style);
  }
  return std::make_unique<TmafThrust>(config.tmaf);
}

/// Error of one axis against its setpoint: position error (position mode only) and velocity
/// error against the target velocity (the feed-forward in position mode).
void accumulateAxisError(const AxisSetpoint& sp, double p, double v, TrackingError& e) {
  if (sp.mode == AxisMode::kPosition) e.position = std::max(e.position, std::abs(sp.position - p));
  e.velocity = std::max(e.velocity, std::abs(sp.velocity - v));
}

}  // namespace

FlightController::FlightController(const FlightControllerConfig& config, const bt::Clock& clock)
    : config_(config),
      clock_(clock),
      law_(makeThrustLaw(config)),
      axes_{AxisController(config.horizontal), AxisController(config.horizontal), AxisController(config.vertical)},
      yaw_(config.max_yaw_rate),
      monitor_(bt::fromSeconds(config.monitor_window)) {}

FlightController::~FlightController() = default;

const char* FlightController::thrustLawName() const {
  return law_->name();
}

void FlightController::resetThrust() {
  law_->reset(Eigen::Vector3d(0.0, 0.0, config_.hover_thrust_percent));
  for (AxisController& axis : axes_) axis.reset();
}

services::FlightSetpoint FlightController::holdHere() const {
  const Eigen::Vector3d& p = state_.pose.position;
  return {AxisSetpoint::holdAt(p.x()), AxisSetpoint::holdAt(p.y()), AxisSetpoint::holdAt(p.z()),
          AxisSetpoint::holdAt(services::yawOf(state_.pose.orientation))};
}

void FlightController::startSetpoint(const FlightSetpoint& setpoint) {
  setpoint_ = setpoint;
  on_trajectory_ = false;  // goTo() plans its line after this
  monitor_.restart(clock_.now());
}

void FlightController::startInFlight(const services::VehicleState& state) {
  state_ = state;
  has_state_ = true;
  accel_filtered_ = state.acceleration;
  ground_z_ = state.pose.position.z();
  phase_ = FlightPhase::kFlying;
  yaw_.reset(services::yawOf(state.pose.orientation));
  resetThrust();
  saturation_ = {};
  startSetpoint(holdHere());
}

FlightCommandResult FlightController::arm() {
  if (!has_state_) return FlightCommandResult::refused("no state estimate yet");
  if (phase_ != FlightPhase::kDisarmed) return FlightCommandResult::refused("already armed");
  phase_ = FlightPhase::kIdle;
  ground_z_ = state_.pose.position.z();
  saturation_ = {};
  startSetpoint(holdHere());
  return FlightCommandResult::ok();
}

FlightCommandResult FlightController::disarm() {
  if (phase_ != FlightPhase::kIdle && phase_ != FlightPhase::kDisarmed) {
    return FlightCommandResult::refused("not on the ground");
  }
  phase_ = FlightPhase::kDisarmed;
  return FlightCommandResult::ok();
}

FlightCommandResult FlightController::takeOff(double altitude) {
  if (!(altitude > 0.0)) return FlightCommandResult::refused("take-off altitude must be positive");
  if (phase_ == FlightPhase::kDisarmed) return FlightCommandResult::refused("not armed");
  if (phase_ == FlightPhase::kIdle) {
    ground_z_ = state_.pose.position.z();
    resetThrust();
  }
  takeoff_target_z_ = ground_z_ + altitude;
  FlightSetpoint sp = holdHere();
  sp.z = AxisSetpoint::holdAt(takeoff_target_z_);
  phase_ = FlightPhase::kTakingOff;
  startSetpoint(sp);
  return FlightCommandResult::ok();
}

namespace {
FlightCommandResult requireAirborne(FlightPhase phase) {
  if (phase == FlightPhase::kFlying || phase == FlightPhase::kTakingOff || phase == FlightPhase::kLanding) {
    return FlightCommandResult::ok();
  }
  return FlightCommandResult::refused("not flying (take off first)");
}
}  // namespace

FlightCommandResult FlightController::holdPosition() {
  return setSetpoint(holdHere());
}

FlightCommandResult FlightController::goTo(const Eigen::Vector3d& position, double yaw) {
  // A goal that moved a little while its line runs (a firmer estimate of the same apple): keep
  // the line and shift its end smoothly rather than plan anew from a vehicle tilted to accelerate.
  const bool retarget = on_trajectory_ && phase_ == FlightPhase::kFlying && position.allFinite() &&
                        (position - trajectory_.to()).norm() <= config_.trajectory.retarget_distance;
  // setSetpoint() only stops following trajectory_; the line itself is still there to retarget.
  FlightCommandResult r = setSetpoint({AxisSetpoint::holdAt(position.x()), AxisSetpoint::holdAt(position.y()),
                                       AxisSetpoint::holdAt(position.z()), AxisSetpoint::holdAt(yaw)});
  if (!r || !config_.trajectory.enabled()) return r;
  const bt::Nanoseconds now = std::max(state_.stamp, clock_.now());
  if (retarget) {
    trajectory_.retarget(position, bt::toSeconds(now - trajectory_start_), config_.trajectory);
    on_trajectory_ = true;
    return r;
  }
  // Moving already (one leaf handing over to the next): keep that velocity and let it fade.
  const Eigen::Vector3d v0 = state_.velocity.norm() > kStillSpeed ? state_.velocity : Eigen::Vector3d::Zero().eval();
  trajectory_ = StraightLineTrajectory(state_.pose.position, position, config_.trajectory, v0);
  trajectory_start_ = now;
  on_trajectory_ = trajectory_.duration() > 0.0;
  return r;
}

FlightCommandResult FlightController::setSetpoint(const FlightSetpoint& setpoint) {
  if (FlightCommandResult ok = requireAirborne(phase_); !ok) return ok;
  for (const AxisSetpoint* a : {&setpoint.x, &setpoint.y, &setpoint.z, &setpoint.yaw}) {
    if (!std::isfinite(a->position) || !std::isfinite(a->velocity) || !std::isfinite(a->acceleration)) {
      return FlightCommandResult::refused("setpoint is not finite");
    }
  }
  phase_ = FlightPhase::kFlying;
  startSetpoint(setpoint);
  return FlightCommandResult::ok();
}

FlightCommandResult FlightController::land() {
  if (FlightCommandResult ok = requireAirborne(phase_); !ok) return ok;
  FlightSetpoint sp = holdHere();
  sp.z = AxisSetpoint::moveAt(-config_.landing_speed);
  phase_ = FlightPhase::kLanding;
  touchdown_since_ = -1.0;
  stalled_since_ = -1.0;
  startSetpoint(sp);
  return FlightCommandResult::ok();
}

bool FlightController::setpointReached(const services::SetpointTolerance& tolerance) const {
  if (phase_ != FlightPhase::kFlying && phase_ != FlightPhase::kTakingOff) return false;
  return monitor_.reached(tolerance, clock_.now(), bt::fromSeconds(config_.max_state_age));
}

bool FlightController::onGround() const {
  switch (phase_) {
    case FlightPhase::kDisarmed:
    case FlightPhase::kIdle:
      return true;
    case FlightPhase::kTakingOff:
    case FlightPhase::kLanding:
      return state_.pose.position.z() - ground_z_ < config_.ground_height;
    case FlightPhase::kFlying:
      break;
  }
  return false;
}

services::FlightSetpoint FlightController::phaseSetpoint() {
  FlightSetpoint sp = setpoint_;
  if (on_trajectory_ && phase_ == FlightPhase::kFlying) {
    const double t = bt::toSeconds(state_.stamp - trajectory_start_);
    if (t >= trajectory_.duration()) {
      on_trajectory_ = false;  // at the goal: setpoint_ holds it
    } else {
      const TrajectorySample r = trajectory_.at(t);
      // The thrust law integrates toward a* and the autopilot then tilts: the acceleration
      // arrives ~0.15 s after it is asked for, so ask for it that much earlier.
      const TrajectorySample ahead = trajectory_.at(t + config_.trajectory.acceleration_lead);
      for (int i = 0; i < 3; ++i) {
        AxisSetpoint& axis = i == 0 ? sp.x : i == 1 ? sp.y : sp.z;
        axis = {AxisMode::kPosition, r.position[i], r.velocity[i], ahead.acceleration[i]};
      }
    }
  }
  if (phase_ == FlightPhase::kTakingOff) {
    // Climb at the take-off speed, then let position mode take over where its own reference
    // velocity would fall below that speed; the axis controller makes the switch bumpless.
    const double switch_z = takeoff_target_z_ - config_.takeoff_speed / config_.vertical.kp;
    if (state_.pose.position.z() < switch_z) sp.z = AxisSetpoint::moveAt(config_.takeoff_speed);
  }
  return sp;
}

Eigen::Vector3d FlightController::outerLoop(const FlightSetpoint& sp, double dt) {
  const Eigen::Vector3d& p = state_.pose.position;
  const Eigen::Vector3d& v = state_.velocity;
  const AxisSetpoint* axis_sp[3] = {&sp.x, &sp.y, &sp.z};
  Eigen::Vector3d a;
  for (int i = 0; i < 3; ++i) a[i] = axes_[i].update(*axis_sp[i], p[i], v[i], dt);
  const double h = a.head<2>().norm();
  if (h > config_.max_accel_horizontal) a.head<2>() *= config_.max_accel_horizontal / h;
  a.z() = std::clamp(a.z(), -config_.max_accel_vertical, config_.max_accel_vertical);
  return a;
}

void FlightController::recordTracking(const FlightSetpoint& sp) {
  TrackingError e;
  e.stamp = state_.stamp;
  const Eigen::Vector3d& p = state_.pose.position;
  const Eigen::Vector3d& v = state_.velocity;
  accumulateAxisError(sp.x, p.x(), v.x(), e);
  accumulateAxisError(sp.y, p.y(), v.y(), e);
  accumulateAxisError(sp.z, p.z(), v.z(), e);
  if (sp.yaw.mode == AxisMode::kPosition) {
    e.yaw = std::abs(services::wrapAngle(sp.yaw.position - services::yawOf(state_.pose.orientation)));
  }
  monitor_.record(e);
}

void FlightController::advancePhase(bool on_ground, double dt) {
  if (phase_ == FlightPhase::kTakingOff &&
      monitor_.reached(config_.takeoff_tolerance, state_.stamp, bt::fromSeconds(config_.max_state_age))) {
    phase_ = FlightPhase::kFlying;
  } else if (phase_ == FlightPhase::kLanding) {
    const bool settled = on_ground && std::abs(state_.velocity.z()) < 0.15;
    touchdown_since_ = settled ? std::max(0.0, touchdown_since_) + dt : -1.0;
    // Commanded down yet not descending, near the take-off height: the ground holds it, even when
    // the drifted altitude estimate says it is a few centimetres up (see touchdown_stall_time).
    const bool stalled = std::abs(state_.velocity.z()) < config_.touchdown_stall_speed &&
                         state_.pose.position.z() - ground_z_ < config_.touchdown_stall_height;
    stalled_since_ = stalled ? std::max(0.0, stalled_since_) + dt : -1.0;
    if (touchdown_since_ >= config_.touchdown_time || stalled_since_ >= config_.touchdown_stall_time)
      phase_ = FlightPhase::kIdle;
  }
}

services::AttitudeCommand FlightController::idleCommand(double thrust_percent) const {
  const double yaw = services::yawOf(state_.pose.orientation);
  return toAttitudeCommand(Eigen::Matrix3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), thrust_percent,
                           state_.stamp);
}

services::AttitudeCommand FlightController::update(const services::VehicleState& state) {
  double dt = config_.nominal_period;
  if (has_state_) {
    dt = bt::toSeconds(state.stamp - state_.stamp);
    if (dt <= 0.0) return command_;
  } else {
    accel_filtered_ = state.acceleration;
  }
  state_ = state;
  has_state_ = true;
  if (config_.accel_filter_hz > 0.0 && state.acceleration.allFinite()) {
    const double k = 1.0 - std::exp(-2.0 * services::kPi * config_.accel_filter_hz * dt);
    accel_filtered_ += k * (state.acceleration - accel_filtered_);
  } else {
    accel_filtered_ = state.acceleration;
  }

  if (phase_ == FlightPhase::kDisarmed || phase_ == FlightPhase::kIdle) {
    yaw_.reset(services::yawOf(state.pose.orientation));
    command_ = idleCommand(phase_ == FlightPhase::kIdle ? config_.idle_thrust_percent : 0.0);
    return command_;
  }

  const bool on_ground = onGround();
  const FlightSetpoint sp = phaseSetpoint();
  accel_desired_ = outerLoop(sp, dt);
  const double yaw_ref = yaw_.update(sp.yaw, dt);
  const LimitedForce limited = law_->update({accel_desired_, accel_filtered_, dt, on_ground});
  force_ = limited.force;

  // Lee: thrust is the desired force projected on the current body z, so a vehicle not yet
  // tilted where it should be does not push in the wrong direction at full strength.
  const Eigen::Vector3d body_z = state.pose.orientation * Eigen::Vector3d::UnitZ();
  const ForceLimits& lim = config_.limits;
  const double raw_thrust = force_.dot(body_z);
  const double thrust = std::clamp(raw_thrust, lim.thrust_min_percent, lim.thrust_max_percent);
  const DesiredRotation desired = desiredRotation(force_, yaw_ref, previous_b1_);
  if (!desired.singular) previous_b1_ = desired.rotation.col(0);
  command_ = toAttitudeCommand(desired.rotation, thrust, state.stamp);

  saturation_.stamp = state.stamp;
  saturation_.thrust_high = limited.thrust_high || raw_thrust > lim.thrust_max_percent;
  saturation_.thrust_low = limited.thrust_low || raw_thrust < lim.thrust_min_percent;
  saturation_.tilt = limited.tilt;
  saturation_.thrust_percent = thrust;
  saturation_.tilt_angle = tiltOf(force_);
  ++saturation_.steps;
  if (saturation_.thrust_high || saturation_.thrust_low) ++saturation_.thrust_saturated_steps;
  if (limited.tilt) ++saturation_.tilt_saturated_steps;

  recordTracking(setpoint_);
  advancePhase(on_ground, dt);
  return command_;
}

}  // namespace dronebee::control
