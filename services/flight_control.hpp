#pragma once
// The flight-control contract the mission leaves call (arm, take off, hold, go to, per-axis
// setpoints, land) and the questions they ask of it (setpoint reached and stable? saturated?).
// The implementation lives in control/ (TMAF thrust + Lee attitude); mocks implement it for tests.
//
// Frames and units: world ENU fixed at take-off, SI, yaw in rad about world z (ZYX convention).
// Every "for a time" check compares stamps of the controller's own clock (a bt::Clock), never the
// wall clock.
#include <cstdint>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "bt_core/clock.hpp"

namespace dronebee::services {

/// How one axis is controlled. Visual servoing flies x in velocity mode while y, z hold position.
enum class AxisMode { kPosition, kVelocity };

/// One axis of a setpoint: x, y, z (m, world) or yaw (rad).
/// Position mode tracks `position`, with `velocity` and `acceleration` as feed-forward (zero for
/// a plain hold). Velocity mode tracks `velocity`, with `acceleration` as feed-forward, and
/// ignores `position`. `acceleration` is ignored on the yaw axis.
struct AxisSetpoint {
  AxisMode mode = AxisMode::kPosition;
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;

  static AxisSetpoint holdAt(double position) { return {AxisMode::kPosition, position, 0.0, 0.0}; }
  static AxisSetpoint moveAt(double velocity) { return {AxisMode::kVelocity, 0.0, velocity, 0.0}; }
};

struct FlightSetpoint {
  AxisSetpoint x, y, z, yaw;
};

/// "Reached and stable": every position-mode axis within `position` (m) / `yaw` (rad) of its
/// target and every axis within `velocity` (m/s) of its target velocity, without a break, for
/// the last `hold_time` seconds of controller time since the setpoint was set.
struct SetpointTolerance {
  double position = 0.05;
  double velocity = 0.10;
  double yaw = 0.05;
  double hold_time = 1.0;
};

enum class FlightPhase {
  kDisarmed,   // motors off
  kIdle,       // armed, on the ground, motors at idle
  kTakingOff,  // climbing to the take-off altitude
  kFlying,     // tracking a setpoint
  kLanding,    // descending until touch-down, then back to kIdle
};

/// Whether the last control step hit a limit, and how often limits were hit since arming.
struct SaturationReport {
  bt::Nanoseconds stamp = 0;
  bool thrust_high = false;  // commanded thrust clipped at the upper limit (100 %)
  bool thrust_low = false;   // clipped at the lower limit (0 % or idle)
  bool tilt = false;         // desired tilt clipped at the tilt limit (35 deg by default)
  double thrust_percent = 0.0;
  double tilt_angle = 0.0;  // rad, commanded tilt after limiting
  std::uint64_t steps = 0;
  std::uint64_t thrust_saturated_steps = 0;
  std::uint64_t tilt_saturated_steps = 0;
};

/// Outcome of a command: accepted, or refused with a reason a log can show.
struct FlightCommandResult {
  bool accepted = true;
  std::string reason;

  static FlightCommandResult ok() { return {}; }
  static FlightCommandResult refused(std::string why) { return {false, std::move(why)}; }
  explicit operator bool() const { return accepted; }
};

class FlightControl {
 public:
  virtual ~FlightControl() = default;

  /// Spins the motors up to idle. Refused without a healthy state estimate or when flying.
  virtual FlightCommandResult arm() = 0;
  /// Stops the motors. Refused unless on the ground (kIdle); a kill switch is not this call.
  virtual FlightCommandResult disarm() = 0;
  /// Climbs to `altitude` metres above the take-off point, holding x, y and yaw.
  virtual FlightCommandResult takeOff(double altitude) = 0;
  /// Holds the current position and yaw (all axes in position mode).
  virtual FlightCommandResult holdPosition() = 0;
  /// Flies to `position` (world, m) and `yaw` (rad), speed limited by the configuration.
  virtual FlightCommandResult goTo(const Eigen::Vector3d& position, double yaw) = 0;
  /// Flies an arbitrary per-axis setpoint; switching modes is bumpless.
  virtual FlightCommandResult setSetpoint(const FlightSetpoint& setpoint) = 0;
  /// Descends at the configured speed until touch-down, then idles (kIdle).
  virtual FlightCommandResult land() = 0;

  virtual FlightPhase phase() const = 0;
  virtual FlightSetpoint setpoint() const = 0;
  /// True when the current setpoint has been reached and held, see SetpointTolerance.
  virtual bool setpointReached(const SetpointTolerance& tolerance) const = 0;
  virtual SaturationReport saturation() const = 0;
};

}  // namespace dronebee::services
