// IMU and SLAM-like pose sensor models.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "sim/imu_model.hpp"
#include "sim/pose_sensor.hpp"
#include "sim_test_util.hpp"

namespace dronebee::sim {
namespace {

using testing::defaultConfig;
using testing::run;

TEST(SimImu, RatesStampsAndWhiteNoiseMatchTheParameters) {
  description::ImuParams p = defaultConfig().sensors.imu;
  p.accel_random_walk = p.gyro_random_walk = 0.0;
  p.vibration_accel = p.vibration_gyro = 0.0;
  ImuModel imu(p, 4, 7);
  const Eigen::Vector3d f(0.1, -0.2, 9.8), w(0.01, 0.02, -0.03);
  Eigen::Vector3d sum_a = Eigen::Vector3d::Zero(), sq_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_g = Eigen::Vector3d::Zero(), sq_g = Eigen::Vector3d::Zero();
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const services::ImuSample s = imu.sample(i, f, w, {}, {});
    const Eigen::Vector3d da = s.accel - f - imu.accelBias(), dg = s.gyro - w - imu.gyroBias();
    sum_a += da;
    sq_a += da.cwiseProduct(da);
    sum_g += dg;
    sq_g += dg.cwiseProduct(dg);
  }
  const double sa = p.accel_noise_density * std::sqrt(p.rate_hz);
  const double sg = p.gyro_noise_density * std::sqrt(p.rate_hz);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(sq_a(k) / n), sa, 0.03 * sa);
    EXPECT_NEAR(std::sqrt(sq_g(k) / n), sg, 0.03 * sg);
    EXPECT_NEAR(sum_a(k) / n, 0.0, 5 * sa / std::sqrt(n));
  }
}

TEST(SimImu, HoveringVehicleReadsGravityAt400Hz) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 2.0;
  Simulator sim(c, 3);
  run(sim, 1.0);
  const std::vector<services::ImuSample> s = sim.takeImu();
  ASSERT_EQ(s.size(), 400u);
  EXPECT_EQ(s[0].stamp, 2'500'000);
  EXPECT_EQ(s.back().stamp, 1'000'000'000);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : s) mean += x.accel / static_cast<double>(s.size());
  EXPECT_NEAR(mean.z(), 9.80665, 0.2);  // + turn-on bias (5 cm/s^2) and vibration (zero mean)
  EXPECT_NEAR(mean.head<2>().norm(), 0.0, 0.2);
}

TEST(SimPoseSensor, LateNoisyAndInOrderWithDropouts) {
  description::PoseSensorParams p = defaultConfig().sensors.pose;
  p.drift_random_walk = 0.0;
  p.dropout_rate = 0.5;
  SlamLikePoseSensor sensor(p, 11);
  services::Pose truth;
  truth.position = Eigen::Vector3d(1, 2, 3);
  std::map<bt::Nanoseconds, bt::Nanoseconds> arrival;  // stamp -> delivery time
  double sq = 0;
  int count = 0;
  bt::Nanoseconds last_stamp = -1;
  const double period = 1.0 / p.rate_hz;
  int captures = 0;
  for (bt::Nanoseconds t = 0; t <= bt::fromSeconds(200.0); t += bt::kNanosPerMilli) {
    if (t >= bt::fromSeconds(captures * period)) {
      sensor.capture(t, truth);
      ++captures;
    }
    for (const services::PoseStamped& out : sensor.deliver(t)) {
      EXPECT_GT(out.stamp, last_stamp);
      last_stamp = out.stamp;
      arrival[out.stamp] = t;
      sq += (out.pose.position - truth.position).squaredNorm();
      ++count;
    }
  }
  for (const auto& [stamp, at] : arrival) {
    EXPECT_GE(bt::toSeconds(at - stamp), p.latency_min - 1e-9);
    EXPECT_LE(bt::toSeconds(at - stamp), p.latency_max + 0.034);  // + in-order wait
  }
  EXPECT_NEAR(std::sqrt(sq / (3.0 * count)), p.position_noise, 0.05 * p.position_noise);
  // Outages: 0.5 / s of 0.2-1.0 s each -> about 23 % of frames missing.
  const double missing = 1.0 - static_cast<double>(count) / captures;
  EXPECT_GT(missing, 0.15);
  EXPECT_LT(missing, 0.32);
}

// The drift is a random walk of drift_random_walk m/sqrt(s) per axis: after T seconds each axis
// is off by N(0, (rw sqrt(T))^2), whatever the capture rate, and what it adds later is
// independent of what it added before. Checked over 300 seeded sensors (900 axis samples: the
// sample sd is within ~2.4 % of the true one, the tolerances are 4 of those).
struct DriftSamples {
  std::vector<Eigen::Vector3d> at_25s, at_100s;
};

DriftSamples driftOverSeeds(const description::PoseSensorParams& p, double rate_hz, int seeds) {
  DriftSamples out;
  services::Pose still;
  const auto period = static_cast<bt::Nanoseconds>(1e9 / rate_hz + 0.5);
  for (int seed = 1; seed <= seeds; ++seed) {
    SlamLikePoseSensor sensor(p, static_cast<std::uint64_t>(seed));
    for (bt::Nanoseconds t = 0; t <= bt::fromSeconds(100.0); t += period) {
      sensor.capture(t, still);
      sensor.deliver(t);
      if (t <= bt::fromSeconds(25.0) && t + period > bt::fromSeconds(25.0)) out.at_25s.push_back(sensor.drift());
    }
    out.at_100s.push_back(sensor.drift());
  }
  return out;
}

double perAxisSd(const std::vector<Eigen::Vector3d>& v) {
  double sq = 0;
  for (const auto& d : v) sq += d.squaredNorm();
  return std::sqrt(sq / (3.0 * static_cast<double>(v.size())));
}

TEST(SimPoseSensor, DriftGrowsAsTheConfiguredRandomWalk) {
  description::PoseSensorParams p = defaultConfig().sensors.pose;
  p.drift_random_walk = 0.004;  // m/sqrt(s): twice the shipped value, so the test reads this one
  const DriftSamples s = driftOverSeeds(p, 30.0, 300);
  ASSERT_EQ(s.at_25s.size(), 300u);
  const double sd25 = perAxisSd(s.at_25s), sd100 = perAxisSd(s.at_100s);
  EXPECT_NEAR(sd25, 0.004 * std::sqrt(25.0), 0.1 * 0.004 * std::sqrt(25.0));     // 2 cm
  EXPECT_NEAR(sd100, 0.004 * std::sqrt(100.0), 0.1 * 0.004 * std::sqrt(100.0));  // 4 cm
  // sqrt(T): four times the time, twice the spread (a drift linear in time would give 4, a
  // bounded one about 1).
  EXPECT_NEAR(sd100 / sd25, 2.0, 0.2);
  // Zero mean, and the walk from 25 s to 100 s is uncorrelated with where it was at 25 s.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double cross = 0, sq_before = 0, sq_after = 0;
  for (std::size_t i = 0; i < s.at_100s.size(); ++i) {
    mean += s.at_100s[i] / static_cast<double>(s.at_100s.size());
    const Eigen::Vector3d later = s.at_100s[i] - s.at_25s[i];
    cross += later.dot(s.at_25s[i]);
    sq_before += s.at_25s[i].squaredNorm();
    sq_after += later.squaredNorm();
  }
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 4 * 0.04 / std::sqrt(300.0));
  EXPECT_LT(std::abs(cross / std::sqrt(sq_before * sq_after)), 4 / std::sqrt(900.0));
}

TEST(SimPoseSensor, DriftDoesNotDependOnTheCaptureRate) {
  // Each capture adds rw sqrt(dt) N(0, 1): at 10 Hz the steps are larger and fewer, the spread
  // after 100 s the same.
  description::PoseSensorParams p = defaultConfig().sensors.pose;
  p.drift_random_walk = 0.004;
  EXPECT_NEAR(perAxisSd(driftOverSeeds(p, 10.0, 300).at_100s), 0.04, 0.004);
}

TEST(SimPoseSensor, DeliveredPosesCarryTheDriftOfTheirCaptureAndNoneWhenOff) {
  description::PoseSensorParams p = defaultConfig().sensors.pose;
  p.drift_random_walk = 0.004;
  p.position_noise = 0.0;  // what is left between a pose and the truth is the drift
  p.dropout_rate = 0.0;
  services::Pose truth;
  truth.position = Eigen::Vector3d(1, 2, 3);
  SlamLikePoseSensor sensor(p, 5), same(p, 5), other(p, 6);
  std::map<bt::Nanoseconds, Eigen::Vector3d> drift_at;  // capture stamp -> drift then
  int delivered = 0;
  for (bt::Nanoseconds t = 0; t <= bt::fromSeconds(60.0); t += 33'333'333) {
    sensor.capture(t, truth);
    same.capture(t, truth);
    other.capture(t, truth);
    drift_at[t] = sensor.drift();
    for (const services::PoseStamped& out : sensor.deliver(t)) {
      ASSERT_EQ(drift_at.count(out.stamp), 1u);
      EXPECT_LT((out.pose.position - truth.position - drift_at[out.stamp]).norm(), 1e-12);
      ++delivered;
    }
  }
  EXPECT_GT(delivered, 1700);
  EXPECT_GT(sensor.drift().norm(), 0.0);
  EXPECT_EQ(sensor.drift(), same.drift()) << "same seed, same walk";
  EXPECT_NE(sensor.drift(), other.drift());

  p.drift_random_walk = 0.0;
  SlamLikePoseSensor still(p, 5);
  for (bt::Nanoseconds t = 0; t <= bt::fromSeconds(60.0); t += 33'333'333) still.capture(t, truth);
  EXPECT_EQ(still.drift(), Eigen::Vector3d::Zero());
}

TEST(SimPoseSensor, SimulatorDeliversAboutThirtyHertz) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 2.0;
  c.sensors.pose.dropout_rate = 0.0;
  Simulator sim(c, 5);
  run(sim, 2.0);
  const auto poses = sim.takePoses();
  EXPECT_GE(poses.size(), 57u);
  EXPECT_LE(poses.size(), 60u);
  for (const auto& p : poses) EXPECT_NEAR((p.pose.position - Eigen::Vector3d(0, 0, 2)).norm(), 0, 0.1);
}

TEST(SimGripperFeedback, VoltageFollowsTheStroke) {
  SimulatorConfig c = defaultConfig();
  c.start_height = 2.0;
  Simulator sim(c, 5);
  sim.setGripperTarget(0.05);
  run(sim, 2.0);
  const auto fb = sim.takeGripperFeedback();
  ASSERT_EQ(fb.size(), 100u);  // 50 Hz
  EXPECT_NEAR(sim.gripper().stroke, 0.05, 1e-9);
  EXPECT_NEAR(fb.back().feedback_volts, 1.65, 0.03);
  EXPECT_NEAR(fb.back().stroke, 0.05, 0.001);
  // Finite speed: 40 mm/s, so 0.5 s in the stroke was about 20 mm.
  EXPECT_NEAR(fb[24].stroke, 0.02, 0.002);
}

}  // namespace
}  // namespace dronebee::sim
