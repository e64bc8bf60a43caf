// Trajectory scoring: an estimate that is the truth moved by a known rigid offset plus seeded
// noise scores the noise alone (and the alignment recovers the offset), the association takes
// the nearest stamp within max_dt, and the readers name the file and line of a bad one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "estimation/slam/trajectory_eval.hpp"
#include "estimation/slam/trajectory_io.hpp"

namespace dronebee::estimation::slam {
namespace {

namespace fs = std::filesystem;

/// A 20 m loop-ish curve, 201 poses 0.1 s apart, turning as it goes.
Trajectory truthCurve() {
  Trajectory t;
  for (int k = 0; k <= 200; ++k) {
    const double s = 0.01 * k * 2 * M_PI;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(3.0 * std::sin(s), 2.0 * (1 - std::cos(s)), 0.3 * std::sin(2 * s));
    p.linear() = Eigen::AngleAxisd(s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.poses.push_back({0.1 * k, p});
  }
  return t;
}

Eigen::Isometry3d offset() {
  Eigen::Isometry3d o = Eigen::Isometry3d::Identity();
  o.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 0.9).normalized()).toRotationMatrix();
  o.translation() = Eigen::Vector3d(5.0, -2.0, 1.0);
  return o;
}

TEST(TrajectoryEval, AKnownOffsetIsAlignedAwayAndTheNoiseIsWhatRemains) {
  const Trajectory gt = truthCurve();
  Trajectory est;
  std::mt19937 rng(42);
  const double sigma = 0.01;
  std::normal_distribution<double> n(0.0, sigma);
  double sum2 = 0;
  for (const StampedPose& p : gt.poses) {
    const Eigen::Vector3d noise(n(rng), n(rng), n(rng));
    sum2 += noise.squaredNorm();
    Eigen::Isometry3d e = offset().inverse() * p.pose;
    e.translation() += noise;
    est.poses.push_back({p.t + 0.004, e});  // stamps a little off: still the nearest
  }
  const double noise_rms = std::sqrt(sum2 / static_cast<double>(gt.poses.size()));
  const TrajectoryScore s = scoreTrajectory(est, gt, 0.02);
  EXPECT_EQ(s.matched, 201);
  EXPECT_NEAR(s.ate_rmse, noise_rms, 0.1 * noise_rms);  // alignment absorbs a little of it
  EXPECT_LE(s.ate_rmse, noise_rms);
  EXPECT_LT((s.alignment.translation() - offset().translation()).norm(), 0.01);
  EXPECT_LT(Eigen::AngleAxisd(s.alignment.linear().transpose() * offset().linear()).angle(), 0.002);
  EXPECT_GT(s.path_length, 15.0);
  EXPECT_GT(s.rpe_segments, 0);
}

TEST(TrajectoryEval, ANoiseFreeCopyScoresZeroAndADriftScoresItsRate) {
  const Trajectory gt = truthCurve();
  EXPECT_LT(scoreTrajectory(gt, gt).ate_rmse, 1e-9);
  // An estimate that stretches every step by 2 %: RPE translation about 2 % per metre.
  Trajectory est = gt;
  for (StampedPose& p : est.poses) p.pose.translation() *= 1.02;
  const TrajectoryScore s = scoreTrajectory(est, gt, 0.02, 2.0);
  EXPECT_NEAR(s.rpe_trans_percent, 2.0, 0.2);
}

TEST(TrajectoryEval, OnlyStampsWithinMaxDtAreAssociated) {
  const Trajectory gt = truthCurve();
  Trajectory est = gt;
  for (std::size_t k = 0; k < est.poses.size(); ++k) est.poses[k].t += (k % 2 ? 0.03 : 0.0);
  EXPECT_EQ(scoreTrajectory(est, gt, 0.02).matched, 101);
  Trajectory two;
  two.poses.assign(gt.poses.begin(), gt.poses.begin() + 2);
  EXPECT_THROW(scoreTrajectory(two, gt), std::runtime_error);
}

TEST(TrajectoryIo, TumRoundTripsAndCountsLostFrames) {
  const fs::path path = fs::temp_directory_path() / "dronebee_slam_traj.txt";
  {
    std::ofstream out(path);
    out << "# header\n";
    for (const StampedPose& p : truthCurve().poses) writeTumLine(out, p.t, p.pose);
    out << "# lost 20.1\n";
  }
  const Trajectory t = readTum(path.string());
  ASSERT_EQ(t.poses.size(), 201u);
  ASSERT_EQ(t.lost.size(), 1u);
  EXPECT_NEAR(t.poses[50].pose.translation().x(), truthCurve().poses[50].pose.translation().x(), 1e-6);
  EXPECT_EQ(scoreTrajectory(t, truthCurve()).lost, 1);
}

TEST(TrajectoryIo, BadFilesNameTheFileAndLine) {
  const fs::path path = fs::temp_directory_path() / "dronebee_slam_bad.txt";
  std::ofstream(path) << "0 1 2 3 0 0 0 1\n1 2 3 x 0 0 0 1\n";
  try {
    readTum(path.string());
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":2"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "1 2 3 4 5\n";
  EXPECT_THROW(readKittiPoses(path.string()), std::runtime_error);
  EXPECT_THROW(readTum("/no/such/file.txt"), std::runtime_error);
  EXPECT_THROW(readTrajectory(path.string(), "bag"), std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam
