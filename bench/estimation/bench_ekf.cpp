// EKF costs per call: IMU propagation (400 Hz in flight), an in-order pose update, and a pose
// 80 ms late (the worst latency of the SLAM-like pose sensor), which replays 32 IMU steps.
#include <benchmark/benchmark.h>

#include "estimation/error_state_ekf.hpp"

namespace {

using namespace dronebee;

services::ImuSample imuAt(bt::Nanoseconds t) {
  services::ImuSample s;
  s.stamp = t;
  s.accel = Eigen::Vector3d(0.05, -0.02, 9.81);
  s.gyro = Eigen::Vector3d(0.01, 0.0, 0.02);
  return s;
}

services::PoseStamped poseAt(bt::Nanoseconds t) {
  services::PoseStamped p;
  p.stamp = t;
  p.covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
  return p;
}

constexpr bt::Nanoseconds kImuPeriod = 2'500'000;  // 400 Hz

void BM_EkfImuPropagation(benchmark::State& state) {
  estimation::ErrorStateEkf ekf{estimation::EkfConfig{}};
  ekf.addPose(poseAt(0));
  bt::Nanoseconds t = 0;
  for (auto _ : state) ekf.addImu(imuAt(t += kImuPeriod));
}
BENCHMARK(BM_EkfImuPropagation);

void BM_EkfPoseUpdate(benchmark::State& state) {
  estimation::EkfConfig config;
  config.gate_chi2 = 0.0;  // measure the update, not the gate
  estimation::ErrorStateEkf ekf(config);
  ekf.addPose(poseAt(0));
  bt::Nanoseconds t = 0;
  const long late_steps = state.range(0);  // IMU steps between stamp and arrival
  for (int i = 0; i < 200; ++i) ekf.addImu(imuAt(t += kImuPeriod));
  for (auto _ : state) {
    state.PauseTiming();
    for (int i = 0; i < 12; ++i) ekf.addImu(imuAt(t += kImuPeriod));  // 30 Hz poses
    state.ResumeTiming();
    benchmark::DoNotOptimize(ekf.addPose(poseAt(t - late_steps * kImuPeriod)));
  }
}
BENCHMARK(BM_EkfPoseUpdate)->Arg(0)->Arg(32)->ArgName("late_imu_steps");

}  // namespace

BENCHMARK_MAIN();
