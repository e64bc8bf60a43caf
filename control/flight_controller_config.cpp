#include "control/flight_controller_config.hpp"

#include <stdexcept>

#include "config/yaml_reader.hpp"
#include "services/so3.hpp"

namespace dronebee::control {
namespace {

void readAxis(const config::YamlReader& yaml, const std::string& prefix, AxisGains& gains) {
  yaml.readInRange(prefix + ".kp", gains.kp, 0.0, 50.0);
  yaml.readInRange(prefix + ".kv", gains.kv, 0.0, 50.0);
  yaml.readInRange(prefix + ".max_velocity", gains.max_velocity, 0.0, 20.0);
  yaml.readInRange(prefix + ".bumpless_tau", gains.bumpless_tau, 0.0, 10.0);
}

}  // namespace

const char* toString(ThrustLawKind kind) {
  return kind == ThrustLawKind::kTmaf ? "TMAF" : "DA-style";
}

FlightControllerConfig loadFlightControllerConfig(const std::string& path) {
  const config::YamlReader yaml(path);
  FlightControllerConfig c;
  // A controller file is whole: each part of the controller is given, none left to a built-in
  // default by omission (the keys inside a part may be).
  for (const char* part :
       {"thrust_law", "limits", "tmaf", "da_style", "trajectory", "outer_loop.horizontal", "outer_loop.vertical"})
    yaml.require(part);

  std::string law = "tmaf";
  yaml.read("thrust_law", law);
  if (law == "tmaf") {
    c.thrust_law = ThrustLawKind::kTmaf;
  } else if (law == "da_style") {
    c.thrust_law = ThrustLawKind::kDaStyle;
  } else {
    yaml.fail("thrust_law", yaml.find("thrust_law"), "expected tmaf or da_style, got " + law);
  }

  double max_tilt_deg = services::radToDeg(c.limits.max_tilt);
  yaml.readInRange("limits.max_tilt_deg", max_tilt_deg, 1.0, 60.0);
  c.limits.max_tilt = services::degToRad(max_tilt_deg);
  yaml.readInRange("limits.thrust_min_percent", c.limits.thrust_min_percent, 0.0, 100.0);
  yaml.readInRange("limits.thrust_max_percent", c.limits.thrust_max_percent, c.limits.thrust_min_percent, 100.0);
  yaml.readInRange("limits.max_accel_horizontal", c.max_accel_horizontal, 0.0, 30.0);
  yaml.readInRange("limits.max_accel_vertical", c.max_accel_vertical, 0.0, 30.0);
  double max_yaw_rate_deg = services::radToDeg(c.max_yaw_rate);
  yaml.readInRange("limits.max_yaw_rate_deg", max_yaw_rate_deg, 0.0, 150.0 + 1e-9);
  c.max_yaw_rate = services::degToRad(max_yaw_rate_deg);

  yaml.readInRange("tmaf.alpha", c.tmaf.alpha, 0.0, 100.0);
  yaml.readInRange("tmaf.beta", c.tmaf.beta, 0.0, 10.0);
  yaml.readInRange("tmaf.alpha_horizontal", c.tmaf.alpha_horizontal, -1.0, 100.0);
  yaml.readInRange("tmaf.beta_horizontal", c.tmaf.beta_horizontal, -1.0, 10.0);
  yaml.readInRange("tmaf.ground_headroom_percent", c.tmaf.ground_headroom_percent, 0.0, 100.0);

  yaml.readInRange("da_style.mass_estimate", c.da_style.mass_estimate, 0.01, 100.0);
  yaml.readInRange("da_style.newtons_per_percent", c.da_style.newtons_per_percent, 1e-4, 100.0);
  yaml.readInRange("da_style.k_a", c.da_style.k_a, 1e-6, 1000.0);

  yaml.readInRange("trajectory.max_speed_horizontal", c.trajectory.max_speed_horizontal, 0.0, 10.0);
  yaml.readInRange("trajectory.max_speed_vertical", c.trajectory.max_speed_vertical, 0.0, 10.0);
  yaml.readInRange("trajectory.max_accel_horizontal", c.trajectory.max_accel_horizontal, 0.0, 20.0);
  yaml.readInRange("trajectory.max_accel_vertical", c.trajectory.max_accel_vertical, 0.0, 20.0);
  yaml.readInRange("trajectory.acceleration_lead", c.trajectory.acceleration_lead, 0.0, 1.0);
  yaml.readInRange("trajectory.retarget_distance", c.trajectory.retarget_distance, 0.0, 1.0);

  readAxis(yaml, "outer_loop.horizontal", c.horizontal);
  readAxis(yaml, "outer_loop.vertical", c.vertical);

  yaml.readInRange("hover_thrust_percent", c.hover_thrust_percent, 1.0, 100.0);
  yaml.readInRange("idle_thrust_percent", c.idle_thrust_percent, 0.0, 30.0);
  yaml.readInRange("accel_filter_hz", c.accel_filter_hz, 0.0, 500.0);
  yaml.readInRange("takeoff_speed", c.takeoff_speed, 0.01, 5.0);
  yaml.readInRange("landing_speed", c.landing_speed, 0.01, 5.0);
  yaml.readInRange("ground_height", c.ground_height, 0.0, 1.0);
  yaml.readInRange("touchdown_time", c.touchdown_time, 0.0, 10.0);
  yaml.readInRange("touchdown_stall_time", c.touchdown_stall_time, 0.0, 30.0);
  yaml.readInRange("touchdown_stall_speed", c.touchdown_stall_speed, 0.0, 1.0);
  yaml.readInRange("touchdown_stall_height", c.touchdown_stall_height, 0.0, 5.0);
  yaml.readInRange("nominal_period", c.nominal_period, 1e-4, 1.0);
  yaml.readInRange("monitor_window", c.monitor_window, 0.1, 600.0);
  yaml.readInRange("max_state_age", c.max_state_age, 1e-3, 10.0);

  c.tmaf.limits = c.limits;
  c.da_style.limits = c.limits;
  yaml.finish();
  return c;
}

}  // namespace dronebee::control
