#pragma once
// A rest-to-rest straight-line trajectory for goTo(): the vehicle leaves its position at rest and
// arrives at the goal at rest, along the line, with the speed and acceleration bounded per axis
// group (horizontal, vertical). Each speed ramp is a half-cosine in velocity (acceleration a
// half-sine), so acceleration starts and ends at zero: the commanded tilt changes smoothly,
// which matters with an apple held 0.84 m ahead of the centre of mass. A step setpoint, which
// this replaces, lets each axis saturate on its own (a dog-leg path) and ends on the position
// loop's exponential tail (time constant 1/kp, 0.8 s horizontally).
//
// Profile of the distance s along the line, peak speed V, ramp time T = pi V / (2 A):
//   ramp up    s = V/2 (t - T/pi sin(pi t / T))        for 0 <= t < T
//   cruise     s = V T / 2 + V (t - T)                 until the ramp down
//   ramp down  mirror of the ramp up, ending at the goal at t = duration()
// A line too short to reach the speed limit peaks at V = sqrt(2 A D / pi) and has no cruise.
//
// Started while moving (velocity v0, e.g. a Retreat handing over to Deliver), the reference keeps
// v0 and lets it die out with a half-cosine over tau = pi/2 |v0| / A, adding the drift
// D(t) = v0 (t/2 + tau/(2 pi) sin(pi t / tau)), v0 tau / 2 in all; the line is planned to end
// that drift short of the goal so that line + drift ends at the goal. Without it a moving
// vehicle would be braked to rest first, then accelerated again.
//
// Retargeted (the goal moved a little while the line runs: VisualServo's estimate of the apple
// firms up as the camera nears it), the line keeps its timing and the reference adds the goal's
// shift d with a smooth step d b(t), b a cycloid from 0 to 1 between now and the line's end
// (rate and acceleration zero at both ends; longer when needed so that the step's own
// acceleration, 2 pi d / T^2 at its peak, stays within a quarter of the limit).
// Planning a fresh line from the vehicle's state instead restarts the acceleration from zero
// while the vehicle is tilted to accelerate: the jaw overshot the apple by 5 cm and swung.
#include <vector>

#include <Eigen/Core>

namespace dronebee::control {

struct TrajectoryLimits {
  double max_speed_horizontal = 1.5;  // m/s, norm of the xy velocity
  double max_speed_vertical = 0.7;    // m/s
  double max_accel_horizontal = 2.5;  // m/s^2, peak of the xy acceleration
  double max_accel_vertical = 1.5;    // m/s^2
  double acceleration_lead = 0.15;    // s the acceleration feed-forward runs ahead (controller lag)
  double retarget_distance = 0.10;    // m: a goTo() this close to the running line's goal retargets it
  bool enabled() const { return max_speed_horizontal > 0.0 && max_accel_horizontal > 0.0; }
};

struct TrajectorySample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2
};

class StraightLineTrajectory {
 public:
  /// A trajectory that stays at `from` (duration 0).
  StraightLineTrajectory() = default;
  StraightLineTrajectory(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const TrajectoryLimits& limits,
                         const Eigen::Vector3d& initial_velocity = Eigen::Vector3d::Zero());

  /// Moves the goal to `to` from `t_now` (s after the start) on, keeping the line's timing (see
  /// above). The duration grows when the shift needs more time than the line has left.
  void retarget(const Eigen::Vector3d& to, double t_now, const TrajectoryLimits& limits);

  /// The state at `t` seconds after the start (clamped to [0, duration()]).
  TrajectorySample at(double t) const;
  double duration() const;
  double peakSpeed() const { return peak_speed_; }  // m/s along the line
  const Eigen::Vector3d& from() const { return from_; }
  const Eigen::Vector3d& to() const { return to_; }

 private:
  /// Distance along the line, its rate and its second derivative at `t`.
  void profile(double t, double& s, double& v, double& a) const;

  Eigen::Vector3d from_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_ = Eigen::Vector3d::Zero();  // unit, zero for a null line
  double length_ = 0.0;
  double peak_speed_ = 0.0;
  double ramp_time_ = 0.0;
  double cruise_time_ = 0.0;
  Eigen::Vector3d initial_velocity_ = Eigen::Vector3d::Zero();  // m/s, dies out over fade_time_
  double fade_time_ = 0.0;
  struct GoalShift {
    Eigen::Vector3d delta;
    double start = 0.0, end = 0.0;  // s after the line's start
  };
  std::vector<GoalShift> shifts_;
};

}  // namespace dronebee::control
