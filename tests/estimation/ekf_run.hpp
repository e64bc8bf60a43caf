#pragma once
// Runs the EKF over a synthetic motion: IMU at its rate, poses at theirs, each pose delivered
// `latency` after its stamp; errors against the truth after a warm-up.
#include <cmath>
#include <deque>

#include "estimation/error_state_ekf.hpp"
#include "tests/estimation/synthetic_motion.hpp"

namespace dronebee::estimation::testing {

struct RunErrors {
  double position_rmse = 0.0;  // m
  double velocity_rmse = 0.0;  // m/s
  double attitude_rmse = 0.0;  // rad
  double position_nees = 0.0;  // mean of dp^T P_pp^-1 dp (3 for a consistent filter)
  int samples = 0;
};

inline EkfConfig configFor(const NoiseModel& noise) {
  EkfConfig c;
  c.accel_noise_density = noise.accel_density;
  c.gyro_noise_density = noise.gyro_density;
  c.accel_random_walk = 1e-4;
  c.gyro_random_walk = 1e-5;
  c.init_velocity_sigma = 1.0;  // starts from the first pose with v = 0 while already moving
  return c;
}

template <typename Motion>
RunErrors runEkf(ErrorStateEkf& ekf, Motion motion, MeasurementSource& source, double duration, double warmup,
                 double latency = 0.0) {
  const bt::Nanoseconds imu_period = bt::fromSeconds(1.0 / source.noise().imu_rate);
  const bt::Nanoseconds pose_period = bt::fromSeconds(1.0 / source.noise().pose_rate);
  const bt::Nanoseconds delay = bt::fromSeconds(latency);
  std::deque<services::PoseStamped> in_flight;
  bt::Nanoseconds next_pose = 0;
  RunErrors e;
  double sp = 0, sv = 0, sa = 0, nees = 0;
  for (bt::Nanoseconds t = 0; t <= bt::fromSeconds(duration); t += imu_period) {
    while (next_pose <= t) {
      in_flight.push_back(source.pose(motion, next_pose));
      next_pose += pose_period;
    }
    ekf.addImu(source.imu(motion, t));
    while (!in_flight.empty() && in_flight.front().stamp + delay <= t) {
      ekf.addPose(in_flight.front());
      in_flight.pop_front();
    }
    if (t < bt::fromSeconds(warmup) || !ekf.initialized()) continue;
    const MotionSample truth = motion(bt::toSeconds(t));
    const services::VehicleState s = ekf.state();
    const Eigen::Vector3d dp = s.pose.position - truth.position;
    sp += dp.squaredNorm();
    sv += (s.velocity - truth.velocity).squaredNorm();
    sa += services::logMap(s.pose.orientation * truth.orientation.conjugate()).squaredNorm();
    nees += dp.dot(ekf.covariance().block<3, 3>(kPos, kPos).ldlt().solve(dp));
    ++e.samples;
  }
  if (e.samples > 0) {
    e.position_rmse = std::sqrt(sp / e.samples);
    e.velocity_rmse = std::sqrt(sv / e.samples);
    e.attitude_rmse = std::sqrt(sa / e.samples);
    e.position_nees = nees / e.samples;
  }
  return e;
}

}  // namespace dronebee::estimation::testing
