#include "control/straight_line_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "services/so3.hpp"

namespace dronebee::control {
namespace {

/// The largest magnitude along `direction` (unit) whose horizontal part stays within
/// `horizontal` and vertical part within `vertical`.
double limitAlong(const Eigen::Vector3d& direction, double horizontal, double vertical) {
  const double h = direction.head<2>().norm();
  const double z = std::abs(direction.z());
  double limit = std::numeric_limits<double>::infinity();
  if (h > 1e-9) limit = std::min(limit, horizontal / h);
  if (z > 1e-9) limit = std::min(limit, vertical / z);
  return limit;
}

}  // namespace

StraightLineTrajectory::StraightLineTrajectory(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                               const TrajectoryLimits& limits, const Eigen::Vector3d& initial_velocity)
    : from_(from), to_(to) {
  Eigen::Vector3d line_end = to;
  if (initial_velocity.allFinite() && initial_velocity.norm() > 1e-6 && limits.max_accel_horizontal > 0.0 &&
      limits.max_accel_vertical > 0.0) {
    initial_velocity_ = initial_velocity;
    fade_time_ = 0.5 * services::kPi *
                 std::max(initial_velocity.head<2>().norm() / limits.max_accel_horizontal,
                          std::abs(initial_velocity.z()) / limits.max_accel_vertical);
    line_end -= 0.5 * fade_time_ * initial_velocity_;
  }
  length_ = (line_end - from).norm();
  if (length_ < 1e-9) return;
  direction_ = (line_end - from) / length_;
  const double speed = limitAlong(direction_, limits.max_speed_horizontal, limits.max_speed_vertical);
  const double accel = limitAlong(direction_, limits.max_accel_horizontal, limits.max_accel_vertical);
  if (!(speed > 0.0) || !(accel > 0.0) || !std::isfinite(speed) || !std::isfinite(accel)) {
    direction_.setZero();  // no motion allowed along this line: stay (the caller's step remains)
    length_ = 0.0;
    return;
  }
  // Two ramps cover pi V^2 / (2 A); a shorter line peaks lower and has no cruise.
  peak_speed_ = std::min(speed, std::sqrt(2.0 * accel * length_ / services::kPi));
  ramp_time_ = services::kPi * peak_speed_ / (2.0 * accel);
  const double ramps_length = peak_speed_ * ramp_time_;
  cruise_time_ = std::max(0.0, (length_ - ramps_length) / peak_speed_);
}

double StraightLineTrajectory::duration() const {
  double d = std::max(2.0 * ramp_time_ + cruise_time_, fade_time_);
  for (const GoalShift& g : shifts_) d = std::max(d, g.end);
  return d;
}

void StraightLineTrajectory::retarget(const Eigen::Vector3d& to, double t_now, const TrajectoryLimits& limits) {
  const Eigen::Vector3d delta = to - to_;
  const double size = delta.norm();
  if (!(size > 1e-9) || !delta.allFinite()) return;
  t_now = std::max(0.0, t_now);
  // A cycloidal step of size d over T peaks at 2 pi d / T^2 in acceleration.
  const double accel = 0.25 * limitAlong(delta / size, limits.max_accel_horizontal, limits.max_accel_vertical);
  double span = std::max(duration() - t_now, 0.0);
  if (accel > 0.0 && std::isfinite(accel)) span = std::max(span, std::sqrt(2.0 * services::kPi * size / accel));
  // Past the line's end (at rest on the goal) this is a short line of its own.
  shifts_.push_back({delta, t_now, t_now + span});
  to_ = to;
}

void StraightLineTrajectory::profile(double t, double& s, double& v, double& a) const {
  const double V = peak_speed_;
  const double T = ramp_time_;
  const double end = 2.0 * ramp_time_ + cruise_time_;
  s = v = a = 0.0;
  if (T <= 0.0) return;
  if (t <= 0.0) return;
  if (t >= end) {
    s = length_;
    return;
  }
  const double w = services::kPi / T;
  if (t < T) {
    s = 0.5 * V * (t - std::sin(w * t) / w);
    v = 0.5 * V * (1.0 - std::cos(w * t));
    a = 0.5 * V * w * std::sin(w * t);
  } else if (t < T + cruise_time_) {
    s = 0.5 * V * T + V * (t - T);
    v = V;
  } else {
    const double r = end - t;  // time left: the ramp down mirrors the ramp up
    s = length_ - 0.5 * V * (r - std::sin(w * r) / w);
    v = 0.5 * V * (1.0 - std::cos(w * r));
    a = -0.5 * V * w * std::sin(w * r);
  }
}

TrajectorySample StraightLineTrajectory::at(double t) const {
  TrajectorySample out;
  if (t >= duration()) {
    out.position = length_ > 0.0 || fade_time_ > 0.0 || !shifts_.empty() ? to_ : from_;
    return out;
  }
  double s = 0.0, v = 0.0, a = 0.0;
  profile(t, s, v, a);
  out.position = from_ + s * direction_;
  out.velocity = v * direction_;
  out.acceleration = a * direction_;
  if (fade_time_ > 0.0) {
    const double u = std::clamp(t, 0.0, fade_time_);
    const double w = services::kPi / fade_time_;
    out.position += initial_velocity_ * (0.5 * u + std::sin(w * u) / (2.0 * w));
    if (t >= 0.0 && t < fade_time_) {
      out.velocity += initial_velocity_ * 0.5 * (1.0 + std::cos(w * t));
      out.acceleration -= initial_velocity_ * 0.5 * w * std::sin(w * t);
    }
  }
  // The line itself still ends at the first goal: the shifts carry it to to_.
  for (const GoalShift& g : shifts_) {
    if (t >= g.end || g.end <= g.start) {
      out.position += g.delta;
      continue;
    }
    if (t <= g.start) continue;
    // b(u) = u - sin(2 pi u) / (2 pi) for u = (t - start) / T: rate and acceleration are zero
    // at both ends, so the shift adds no step to the acceleration fed forward.
    const double span = g.end - g.start;
    const double w = 2.0 * services::kPi / span;
    const double u = t - g.start;
    out.position += g.delta * (u / span - std::sin(w * u) / (2.0 * services::kPi));
    out.velocity += g.delta * (1.0 - std::cos(w * u)) / span;
    out.acceleration += g.delta * w * std::sin(w * u) / span;
  }
  return out;
}

}  // namespace dronebee::control
