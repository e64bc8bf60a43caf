#pragma once
// Every gain and limit of the flight controller, loaded from YAML (configs/control/).
#include <string>

#include "control/axis_controller.hpp"
#include "control/da_style_thrust.hpp"
#include "control/straight_line_trajectory.hpp"
#include "control/tmaf.hpp"
#include "services/so3.hpp"

namespace dronebee::control {

enum class ThrustLawKind { kTmaf, kDaStyle };

struct FlightControllerConfig {
  ThrustLawKind thrust_law = ThrustLawKind::kTmaf;
  TmafParams tmaf;
  DaStyleParams da_style;
  ForceLimits limits;  // copied into both laws' params by loadFlightControllerConfig
  AxisGains horizontal{1.2, 2.5, 2.0, 0.5};
  AxisGains vertical{1.5, 3.0, 0.8, 0.5};
  double max_accel_horizontal = 4.0;  // m/s^2, norm of the commanded horizontal acceleration
  double max_accel_vertical = 3.0;    // m/s^2, |a*_z|
  // goTo() flies a straight line within these (see straight_line_trajectory.hpp); speeds <= 0
  // turn that off (goTo() is then a step of the position setpoint).
  TrajectoryLimits trajectory;
  double max_yaw_rate = services::degToRad(150.0);  // rad/s, the autopilot's limit
  double hover_thrust_percent = 50.0;               // initial TMAF state and DA-style bumpless start
  double idle_thrust_percent = 5.0;                 // armed on the ground
  double accel_filter_hz = 15.0;                    // first-order low-pass on the measured acceleration, 0 = off
  double takeoff_speed = 0.5;                       // m/s
  double landing_speed = 0.3;                       // m/s
  double ground_height = 0.05;                      // m above the take-off point still counted as "on ground"
  double touchdown_time = 0.5;                      // s on the ground (low, slow) before landing ends
  // The height test trusts the estimate's altitude, which drifts with the pose source (the
  // SLAM-like sensor's 2 mm/sqrt(s) is 4 cm after a 7-minute mission, beside ground_height's
  // 5 cm). A descent commanded but stalled this long, this near the take-off height, is the
  // ground too (what autopilots' land detectors look for).
  double touchdown_stall_time = 1.5;     // s with |vz| under touchdown_stall_speed
  double touchdown_stall_speed = 0.05;   // m/s
  double touchdown_stall_height = 0.30;  // m above the take-off point, at most
  double nominal_period = 0.01;          // s, assumed for the first step
  double monitor_window = 10.0;          // s of tracking history kept for setpointReached()
  double max_state_age = 0.2;            // s: older state means "not reached"
  services::SetpointTolerance takeoff_tolerance{0.10, 0.20, 0.1, 0.3};
};

/// Reads a YAML file; throws std::runtime_error naming the file, the key and the line on a bad
/// value. Keys not in the file keep their defaults.
FlightControllerConfig loadFlightControllerConfig(const std::string& path);

const char* toString(ThrustLawKind kind);

}  // namespace dronebee::control
