// Late poses (buffer and replay), outlier gating, health, invalid input.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "tests/estimation/ekf_run.hpp"

namespace dronebee::estimation {
namespace {

using testing::configFor;
using testing::MeasurementSource;
using testing::NoiseModel;

void expectSameState(const ErrorStateEkf& a, const ErrorStateEkf& b, double tol) {
  EXPECT_EQ(a.nominal().stamp, b.nominal().stamp);
  EXPECT_NEAR((a.nominal().position - b.nominal().position).norm(), 0.0, tol);
  EXPECT_NEAR((a.nominal().velocity - b.nominal().velocity).norm(), 0.0, tol);
  EXPECT_NEAR(a.nominal().orientation.angularDistance(b.nominal().orientation), 0.0, tol);
  EXPECT_NEAR((a.covariance() - b.covariance()).norm(), 0.0, tol);
}

TEST(EkfTimeline, LatePosesGiveTheSameEstimateAsTimelyOnes) {
  NoiseModel noise;
  MeasurementSource source(noise, 11);
  ErrorStateEkf timely(configFor(noise)), late(configFor(noise));
  std::vector<services::PoseStamped> pending;
  const bt::Nanoseconds imu_period = bt::fromMillis(2.5);
  for (bt::Nanoseconds t = 0; t <= bt::fromSeconds(5.0); t += imu_period) {
    const services::ImuSample imu = source.imu(testing::constantTurn, t);
    if (t % bt::fromMillis(35) == 0) {
      const services::PoseStamped p = source.pose(testing::constantTurn, t);
      timely.addImu(imu);
      timely.addPose(p);  // at its own stamp, no replay
      pending.push_back(p);
    } else {
      timely.addImu(imu);
    }
    late.addImu(imu);
    // Deliver what is 60 ms old, the two oldest in reverse order (out of order too).
    std::vector<services::PoseStamped> due;
    while (!pending.empty() && pending.front().stamp + bt::fromMillis(60) <= t) {
      due.push_back(pending.front());
      pending.erase(pending.begin());
    }
    std::reverse(due.begin(), due.end());
    for (const auto& p : due) late.addPose(p);
  }
  for (const auto& p : pending) late.addPose(p);
  expectSameState(timely, late, 1e-9);
  EXPECT_GT(late.stats().poses_late, 100u);
  EXPECT_GT(late.stats().replayed_steps, 2000u);
  EXPECT_EQ(timely.stats().poses_late, 0u);
}

TEST(EkfTimeline, PosesNewerThanTheImuWaitAndOlderThanTheHistoryAreRefused) {
  NoiseModel noise;
  MeasurementSource source(noise, 12);
  ErrorStateEkf ekf(configFor(noise));
  ASSERT_EQ(ekf.addPose(source.pose(testing::constantVelocity, 0)).status, PoseStatus::kInitialized);
  for (bt::Nanoseconds t = 0; t <= bt::fromSeconds(1.0); t += bt::fromMillis(2.5)) {
    ekf.addImu(source.imu(testing::constantVelocity, t));
  }
  const auto future = ekf.addPose(source.pose(testing::constantVelocity, bt::fromSeconds(1.1)));
  EXPECT_EQ(future.status, PoseStatus::kQueued);
  const auto old = ekf.addPose(source.pose(testing::constantVelocity, bt::fromSeconds(0.2)));
  EXPECT_EQ(old.status, PoseStatus::kTooOld);  // history is 0.5 s
  for (bt::Nanoseconds t = bt::fromSeconds(1.0025); t <= bt::fromSeconds(1.2); t += bt::fromMillis(2.5)) {
    ekf.addImu(source.imu(testing::constantVelocity, t));
  }
  EXPECT_EQ(ekf.stats().poses_accepted, 1u);  // the queued one, once the IMU passed it
  EXPECT_EQ(ekf.stats().poses_too_old, 1u);
}

class EkfGating : public ::testing::Test {
 protected:
  EkfGating() : source_(noise_, 13), ekf_(configFor(noise_)) {}

  void fly(double until, const Eigen::Vector3d& pose_offset = Eigen::Vector3d::Zero(), bool poses = true) {
    for (; t_ <= bt::fromSeconds(until); t_ += bt::fromMillis(2.5)) {
      ekf_.addImu(source_.imu(testing::constantVelocity, t_));
      if (poses && t_ % bt::fromMillis(35) == 0) {
        services::PoseStamped p = source_.pose(testing::constantVelocity, t_);
        p.pose.position += pose_offset;
        last_ = ekf_.addPose(p);
      }
    }
  }

  NoiseModel noise_;
  MeasurementSource source_;
  ErrorStateEkf ekf_;
  bt::Nanoseconds t_ = 0;
  PoseResult last_;
};

TEST_F(EkfGating, AnOutlierIsRejectedAndLeavesTheStateAlone) {
  fly(5.0);
  ASSERT_EQ(ekf_.health(), EkfHealth::kOk);
  const Eigen::Vector3d before = ekf_.nominal().position;
  services::PoseStamped outlier = source_.pose(testing::constantVelocity, ekf_.nominal().stamp);
  outlier.pose.position += Eigen::Vector3d(0.5, 0.0, 0.0);
  const PoseResult r = ekf_.addPose(outlier);
  EXPECT_EQ(r.status, PoseStatus::kRejected);
  EXPECT_GT(r.mahalanobis2, ekf_.config().gate_chi2);
  EXPECT_EQ(ekf_.nominal().position, before);
  EXPECT_EQ(ekf_.health(), EkfHealth::kOk);
}

TEST_F(EkfGating, APersistentJumpMeansDivergedThenRestartsAtTheNewPose) {
  fly(5.0);
  const Eigen::Vector3d jump(1.0, -0.5, 0.0);  // e.g. SLAM relocalised into another frame
  const int needed = ekf_.config().divergence_rejections;
  fly(5.0 + 0.035 * needed, jump);
  EXPECT_EQ(ekf_.health(), EkfHealth::kDiverged);
  fly(5.0 + 0.035 * (needed + 3), jump);
  EXPECT_EQ(ekf_.stats().reinitializations, 1u);
  EXPECT_EQ(ekf_.health(), EkfHealth::kOk);
  fly(8.0, jump);
  const Eigen::Vector3d truth = testing::constantVelocity(bt::toSeconds(t_)).position + jump;
  EXPECT_NEAR((ekf_.nominal().position - truth).norm(), 0.0, 0.03);
}

TEST_F(EkfGating, HealthGoesStaleWithoutPosesAndRecovers) {
  EXPECT_EQ(ekf_.health(), EkfHealth::kUninitialized);
  fly(3.0);
  EXPECT_EQ(ekf_.health(), EkfHealth::kOk);
  fly(3.4, Eigen::Vector3d::Zero(), false);
  EXPECT_EQ(ekf_.health(), EkfHealth::kOk);  // 0.4 s < stale_pose
  fly(4.0, Eigen::Vector3d::Zero(), false);
  EXPECT_EQ(ekf_.health(), EkfHealth::kStalePose);
  EXPECT_EQ(ekf_.health(ekf_.nominal().stamp + bt::fromSeconds(5.0)), EkfHealth::kStalePose);
  fly(4.5);
  EXPECT_EQ(ekf_.health(), EkfHealth::kOk);
}

TEST_F(EkfGating, InvalidPosesAreRefused) {
  fly(1.0);
  services::PoseStamped p = source_.pose(testing::constantVelocity, ekf_.nominal().stamp);
  p.covariance(0, 0) = -1.0;
  EXPECT_EQ(ekf_.addPose(p).status, PoseStatus::kInvalid);
  p = source_.pose(testing::constantVelocity, ekf_.nominal().stamp);
  p.pose.position.x() = NAN;
  EXPECT_EQ(ekf_.addPose(p).status, PoseStatus::kInvalid);
  EXPECT_EQ(ekf_.stats().poses_invalid, 2u);
}

}  // namespace
}  // namespace dronebee::estimation
