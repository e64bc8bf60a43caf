#include "sim/waypoint_pilot.hpp"

#include <algorithm>
#include <cmath>

#include "config/config_error.hpp"
#include "config/yaml_reader.hpp"

namespace dronebee::sim {

Trajectory::Trajectory(std::vector<Waypoint> waypoints) : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) throw config::ConfigError("trajectory: no waypoints");
  std::stable_sort(waypoints_.begin(), waypoints_.end(),
                   [](const Waypoint& a, const Waypoint& b) { return a.t < b.t; });
}

Trajectory Trajectory::load(const std::string& name, const WorldParams& w) {
  const Eigen::Vector3d home = w.takeoff;
  const double stand = w.rig.front_x - 1.0;  // 1 m in front of the trellis
  const double h = w.rig.region_bottom + 0.5 * w.rig.region_height;
  const double yaw = w.takeoff_yaw;
  auto at = [&](double t, double x, double y, double z) { return Waypoint{t, Eigen::Vector3d(x, y, z), yaw}; };
  if (name == "hover") {
    return Trajectory({at(0, home.x(), home.y(), 0), at(4, home.x(), home.y(), h), at(1e6, home.x(), home.y(), h)});
  }
  if (name == "approach") {
    return Trajectory({at(0, home.x(), home.y(), 0), at(4, home.x(), home.y(), h), at(9, stand, 0, h),
                       at(12, w.rig.front_x - 0.8, 0, h), at(1e6, w.rig.front_x - 0.8, 0, h)});
  }
  if (name == "survey") {
    const double y = 0.5 * w.rig.region_width - 0.2;
    const double lo = w.rig.region_bottom + 0.15, hi = w.rig.region_bottom + w.rig.region_height - 0.1;
    return Trajectory({at(0, home.x(), home.y(), 0), at(4, home.x(), home.y(), h), at(9, stand, 0, lo),
                       at(14, stand, y, lo), at(19, stand, y, hi), at(27, stand, -y, hi), at(32, stand, -y, lo),
                       at(37, stand, 0, lo), at(1e6, stand, 0, lo)});
  }
  config::YamlReader file(name);
  std::vector<Waypoint> wps;
  for (const config::YamlReader::Section& s : file.root().list("waypoints")) {
    wps.push_back(Waypoint{s.number("t", 0.0, 1e6), s.vec3("position"), s.number("yaw_deg", 0.0) * M_PI / 180});
  }
  if (wps.empty()) file.root().fail("waypoints", "missing or empty (or use hover, approach, survey)");
  file.finish();
  return Trajectory(std::move(wps));
}

void Trajectory::sample(double t, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a, double* yaw) const {
  if (t <= waypoints_.front().t || waypoints_.size() == 1) {
    *p = waypoints_.front().position;
    v->setZero();
    a->setZero();
    *yaw = waypoints_.front().yaw;
    return;
  }
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    const Waypoint& w0 = waypoints_[i - 1];
    const Waypoint& w1 = waypoints_[i];
    if (t > w1.t) continue;
    const double span = std::max(1e-6, w1.t - w0.t);
    const double s = (t - w0.t) / span;
    // Smoothstep 3 s^2 - 2 s^3 and its derivatives.
    const double f = s * s * (3 - 2 * s), df = 6 * s * (1 - s) / span, ddf = (6 - 12 * s) / (span * span);
    const Eigen::Vector3d d = w1.position - w0.position;
    *p = w0.position + f * d;
    *v = df * d;
    *a = ddf * d;
    *yaw = w0.yaw + f * (w1.yaw - w0.yaw);
    return;
  }
  *p = waypoints_.back().position;
  v->setZero();
  a->setZero();
  *yaw = waypoints_.back().yaw;
}

WaypointPilot::WaypointPilot(Trajectory trajectory) : trajectory_(std::move(trajectory)) {}

services::AttitudeCommand WaypointPilot::command(double t, const services::VehicleState& s,
                                                 double hover_percent) const {
  constexpr double kG = 9.80665, kP = 2.5, kD = 2.8;  // ~0.4 Hz, well damped
  Eigen::Vector3d p, v, a;
  double yaw = 0;
  trajectory_.sample(t, &p, &v, &a, &yaw);
  Eigen::Vector3d acc = kP * (p - s.pose.position) + kD * (v - s.velocity) + a;
  acc.head<2>() = acc.head<2>().cwiseMax(-3.0).cwiseMin(3.0);
  acc.z() = std::clamp(acc.z(), -4.0, 4.0);
  // Tilt the thrust towards the wanted acceleration, expressed in the yaw-rotated frame (FLU).
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const double ax = c * acc.x() + sn * acc.y(), ay = -sn * acc.x() + c * acc.y();
  const double up = kG + acc.z();
  services::AttitudeCommand cmd;
  cmd.pitch = std::atan2(ax, up);                  // nose down (positive pitch, FLU) accelerates forward
  cmd.roll = std::atan2(-ay, std::hypot(ax, up));  // right roll (positive) accelerates to -y
  cmd.yaw = yaw;
  cmd.yaw_mode = services::YawMode::kAngle;
  const double thrust_ratio = std::sqrt(ax * ax + ay * ay + up * up) / kG;
  cmd.thrust_percent = std::clamp(hover_percent * thrust_ratio, 0.0, 100.0);
  return cmd;
}

}  // namespace dronebee::sim
