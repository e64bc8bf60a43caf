// The EKF on synthetic trajectories with known noise: accuracy, consistency, bias estimates,
// the gravity-free acceleration it hands the controller.
#include <gtest/gtest.h>

#include "tests/estimation/ekf_run.hpp"

namespace dronebee::estimation {
namespace {

using testing::configFor;
using testing::MeasurementSource;
using testing::NoiseModel;
using testing::runEkf;

TEST(EkfSynthetic, ConstantVelocityBeatsThePoseNoise) {
  NoiseModel noise;
  MeasurementSource source(noise, 1);
  ErrorStateEkf ekf(configFor(noise));
  const auto e = runEkf(ekf, testing::constantVelocity, source, 20.0, 5.0);
  ASSERT_GT(e.samples, 5000);
  EXPECT_LT(e.position_rmse, 0.6 * noise.pose_position_sigma * std::sqrt(3.0));
  EXPECT_LT(e.velocity_rmse, 0.03);
  EXPECT_LT(e.attitude_rmse, noise.pose_attitude_sigma);
  EXPECT_GT(e.position_nees, 0.5);  // consistent: near 3, neither over- nor under-confident
  EXPECT_LT(e.position_nees, 8.0);
  EXPECT_EQ(ekf.health(), EkfHealth::kOk);
  // A 0.999 gate on honest noise rejects about one in a thousand; allow a few.
  EXPECT_LT(ekf.stats().poses_rejected, ekf.stats().poses_accepted / 100);
}

TEST(EkfSynthetic, ConstantTurnTracksAndReportsCentripetalAcceleration) {
  NoiseModel noise;
  MeasurementSource source(noise, 2);
  ErrorStateEkf ekf(configFor(noise));
  const auto e = runEkf(ekf, testing::constantTurn, source, 20.0, 5.0);
  EXPECT_LT(e.position_rmse, 0.6 * noise.pose_position_sigma * std::sqrt(3.0));
  EXPECT_LT(e.velocity_rmse, 0.03);
  EXPECT_LT(e.attitude_rmse, noise.pose_attitude_sigma);
  // Gravity-free, world frame: 0.5 m/s^2 toward the centre; noise of one sample is
  // accel_density * sqrt(400 Hz) = 0.04 m/s^2 per axis.
  const services::VehicleState s = ekf.state();
  const testing::MotionSample truth = testing::constantTurn(bt::toSeconds(s.stamp));
  EXPECT_NEAR((s.acceleration - truth.acceleration).norm(), 0.0, 0.2);
  EXPECT_NEAR((s.angular_velocity - truth.angular_velocity).norm(), 0.0, 0.02);
}

TEST(EkfSynthetic, EstimatesBothImuBiasesInATurn) {
  NoiseModel noise;
  noise.accel_bias = Eigen::Vector3d(0.12, -0.08, 0.05);
  noise.gyro_bias = Eigen::Vector3d(0.01, -0.02, 0.015);
  MeasurementSource source(noise, 3);
  ErrorStateEkf ekf(configFor(noise));
  const auto e = runEkf(ekf, testing::constantTurn, source, 60.0, 20.0);
  EXPECT_LT(e.position_rmse, 0.015);
  EXPECT_NEAR((ekf.nominal().accel_bias - noise.accel_bias).norm(), 0.0, 0.02);
  EXPECT_NEAR((ekf.nominal().gyro_bias - noise.gyro_bias).norm(), 0.0, 0.001);
}

TEST(EkfSynthetic, SensorPoseWithExtrinsicsEqualsBodyPose) {
  NoiseModel noise;
  MeasurementSource a(noise, 4), b(noise, 4);
  ErrorStateEkf body(configFor(noise)), camera(configFor(noise));
  Eigen::Isometry3d t_bs = Eigen::Isometry3d::Identity();
  t_bs.translate(Eigen::Vector3d(0.12, -0.03, 0.05));
  t_bs.rotate(Eigen::AngleAxisd(-0.5 * services::kPi, Eigen::Vector3d::UnitZ()));
  for (bt::Nanoseconds t = 0; t < bt::fromSeconds(3.0); t += bt::fromMillis(2.5)) {
    body.addImu(a.imu(testing::constantTurn, t));
    camera.addImu(b.imu(testing::constantTurn, t));
    if (t % bt::fromMillis(50) == 0) {
      const services::PoseStamped pb = a.pose(testing::constantTurn, t);
      services::PoseStamped ps = b.pose(testing::constantTurn, t);
      // Sensor pose from the same (noisy) body pose: T_W_S = T_W_B T_B_S; same covariance
      // carried the other way, so both filters see the same information.
      ps.pose.orientation = pb.pose.orientation * Eigen::Quaterniond(t_bs.rotation());
      ps.pose.position = pb.pose.position + pb.pose.orientation * t_bs.translation();
      const Eigen::Vector3d lever = pb.pose.orientation * t_bs.translation();
      Eigen::Matrix<double, 6, 6> j = Eigen::Matrix<double, 6, 6>::Identity();
      j.topRightCorner<3, 3>() = -services::skew(lever);
      ps.covariance = j * pb.covariance * j.transpose();
      body.addPose(pb);
      camera.addSensorPose(ps, t_bs);
    }
  }
  EXPECT_NEAR((body.nominal().position - camera.nominal().position).norm(), 0.0, 1e-9);
  EXPECT_NEAR(body.nominal().orientation.angularDistance(camera.nominal().orientation), 0.0, 1e-9);
}

}  // namespace
}  // namespace dronebee::estimation
