#pragma once
// The flight controller: implements services::FlightControl and, once per control period, turns
// the state estimate into the autopilot command. Per step:
//   setpoint (phase) -> per-axis outer loop -> a* -> thrust law (TMAF or DA-style) -> feasible
//   force -> Lee desired rotation -> {roll, pitch, yaw, thrust %}.
// Time: dt comes from the state stamps; "stable for a time" from the injected clock.
#include <memory>

#include "bt_core/clock.hpp"
#include "control/flight_controller_config.hpp"
#include "control/setpoint_monitor.hpp"
#include "control/straight_line_trajectory.hpp"
#include "services/attitude_command.hpp"
#include "services/flight_control.hpp"
#include "services/geometry.hpp"

namespace dronebee::control {

class FlightController final : public services::FlightControl {
 public:
  FlightController(const FlightControllerConfig& config, const bt::Clock& clock);
  ~FlightController() override;

  /// One control step on the latest estimate (pose, velocity, gravity-free acceleration).
  /// Returns the command for the autopilot. A state with a stamp not newer than the last one
  /// repeats the last command.
  services::AttitudeCommand update(const services::VehicleState& state);

  /// For simulation runs that start airborne: armed, flying, holding `state`'s position and yaw,
  /// thrust law started from the hover estimate.
  void startInFlight(const services::VehicleState& state);

  // services::FlightControl
  services::FlightCommandResult arm() override;
  services::FlightCommandResult disarm() override;
  services::FlightCommandResult takeOff(double altitude) override;
  services::FlightCommandResult holdPosition() override;
  services::FlightCommandResult goTo(const Eigen::Vector3d& position, double yaw) override;
  services::FlightCommandResult setSetpoint(const services::FlightSetpoint& setpoint) override;
  services::FlightCommandResult land() override;
  services::FlightPhase phase() const override { return phase_; }
  services::FlightSetpoint setpoint() const override { return setpoint_; }
  bool setpointReached(const services::SetpointTolerance& tolerance) const override;
  services::SaturationReport saturation() const override { return saturation_; }

  /// The line the last goTo() flies (duration 0 when it was a step or none is active).
  const StraightLineTrajectory* activeTrajectory() const { return on_trajectory_ ? &trajectory_ : nullptr; }

  /// Diagnostics of the last step.
  const Eigen::Vector3d& desiredAcceleration() const { return accel_desired_; }
  const Eigen::Vector3d& filteredAcceleration() const { return accel_filtered_; }
  const Eigen::Vector3d& desiredForce() const { return force_; }
  const services::AttitudeCommand& lastCommand() const { return command_; }
  const FlightControllerConfig& config() const { return config_; }
  const char* thrustLawName() const;

 private:
  void startSetpoint(const services::FlightSetpoint& setpoint);
  services::FlightSetpoint holdHere() const;
  services::FlightSetpoint phaseSetpoint();
  void advancePhase(bool on_ground, double dt);
  bool onGround() const;
  void resetThrust();
  Eigen::Vector3d outerLoop(const services::FlightSetpoint& sp, double dt);
  void recordTracking(const services::FlightSetpoint& sp);
  services::AttitudeCommand idleCommand(double thrust_percent) const;

  FlightControllerConfig config_;
  const bt::Clock& clock_;
  std::unique_ptr<ThrustLaw> law_;
  AxisController axes_[3];
  YawReference yaw_;
  SetpointMonitor monitor_;

  services::FlightPhase phase_ = services::FlightPhase::kDisarmed;
  services::FlightSetpoint setpoint_;
  // The line goTo() flies; the reference follows it from `trajectory_start_` (state stamps) while
  // setpoint_ holds the goal, which setpoint() reports and setpointReached() judges against.
  bool on_trajectory_ = false;
  StraightLineTrajectory trajectory_;
  bt::Nanoseconds trajectory_start_ = 0;
  bool has_state_ = false;
  services::VehicleState state_;
  double ground_z_ = 0.0;  // take-off point altitude
  double takeoff_target_z_ = 0.0;
  double touchdown_since_ = -1.0;  // s on the ground while landing, <0 when not
  double stalled_since_ = -1.0;    // s of stalled descent near the ground while landing, <0 when not
  Eigen::Vector3d accel_desired_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_filtered_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_b1_ = Eigen::Vector3d::UnitX();
  services::AttitudeCommand command_;
  services::SaturationReport saturation_;
};

}  // namespace dronebee::control
