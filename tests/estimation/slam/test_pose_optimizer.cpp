// Motion-only pose optimisation on synthetic stereo observations: exact from a perturbed start
// without noise, near the truth (and inside its own covariance) with noise, and unmoved by
// gross outliers, which it flags.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "estimation/slam/pose_optimizer.hpp"
#include "synthetic_scene.hpp"

namespace dronebee::estimation::slam {
namespace {

using testing::cameraAt;
using testing::perturbation;
using testing::randomPoints;
using testing::rotationError;
using testing::syntheticCamera;

struct Scene {
  RectifiedGeometry cam = syntheticCamera();
  Eigen::Isometry3d truth = cameraAt(Eigen::Vector3d(0.2, -0.05, 0.3), 0.1);
  std::vector<PoseObservationInput> obs;
};

/// Every third observation is left-only; noise is N(0, noise_px) on each coordinate.
Scene makeScene(int n, double noise_px, std::uint32_t seed) {
  Scene s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const Eigen::Vector3d& p : randomPoints(n, rng)) {
    double u, v, ur;
    if (!projectStereo(s.cam, s.truth * p, u, v, ur)) continue;
    if (u < 0 || v < 0 || u > s.cam.width - 1 || v > s.cam.height - 1) continue;
    PoseObservationInput o;
    o.point_world = p;
    o.u = u + noise_px * noise(rng);
    o.v = v + noise_px * noise(rng);
    o.u_right = s.obs.size() % 3 == 2 ? -1.0 : ur + noise_px * noise(rng);
    o.sigma = noise_px > 0 ? noise_px : 1.0;
    s.obs.push_back(o);
  }
  return s;
}

TEST(PoseOptimizer, NoiseFreeObservationsGiveTheExactPoseFromAPerturbedStart) {
  const Scene s = makeScene(150, 0.0, 1);
  ASSERT_GT(s.obs.size(), 100u);
  const PoseOptimizerResult r = optimizePose(s.cam, s.obs, perturbation(0.05, 0.10) * s.truth);
  EXPECT_EQ(r.inliers, static_cast<int>(s.obs.size()));
  EXPECT_LT((r.T_cw.inverse().translation() - s.truth.inverse().translation()).norm(), 1e-6);
  EXPECT_LT(rotationError(r.T_cw, s.truth), 1e-7);
}

TEST(PoseOptimizer, NoisyObservationsLandNearTheTruthWithinTheCovariance) {
  const Scene s = makeScene(200, 0.7, 2);
  const PoseOptimizerResult r = optimizePose(s.cam, s.obs, perturbation(0.03, 0.05) * s.truth);
  const Eigen::Vector3d dp = r.T_cw.inverse().translation() - s.truth.inverse().translation();
  EXPECT_LT(dp.norm(), 0.01);
  EXPECT_LT(rotationError(r.T_cw, s.truth), 0.2 * M_PI / 180);
  ASSERT_TRUE(r.covariance_ok);
  // The error as the covariance states it: [position, world rotation error] of T_world_camera.
  const Eigen::Isometry3d T_wc = r.T_cw.inverse(), T_wc_true = s.truth.inverse();
  const Eigen::AngleAxisd rot(T_wc.linear() * T_wc_true.linear().transpose());
  Eigen::Matrix<double, 6, 1> e;
  e << dp, rot.angle() * rot.axis();
  const double mahalanobis2 = e.dot(r.covariance.ldlt().solve(e));
  EXPECT_LT(mahalanobis2, 22.46);  // chi-square, 6 dof, 99.9 %
  // Not absurdly loose either: the position sigma is millimetres at a few metres.
  EXPECT_LT(std::sqrt(r.covariance(0, 0)), 0.01);
  EXPECT_GT(std::sqrt(r.covariance(0, 0)), 1e-5);
}

/// The mean NEES e^T P^-1 e of the optimised pose over `draws` noise draws (1 px).
double meanNees(const PoseOptimizerParams& params, int draws) {
  double nees = 0;
  for (int k = 0; k < draws; ++k) {
    const Scene s = makeScene(120, 1.0, 100 + static_cast<std::uint32_t>(k));
    const PoseOptimizerResult r = optimizePose(s.cam, s.obs, perturbation(0.02, 0.03) * s.truth, params);
    EXPECT_TRUE(r.covariance_ok);
    const Eigen::Isometry3d T_wc = r.T_cw.inverse(), T_wc_true = s.truth.inverse();
    const Eigen::AngleAxisd rot(T_wc.linear() * T_wc_true.linear().transpose());
    Eigen::Matrix<double, 6, 1> e;
    e << T_wc.translation() - T_wc_true.translation(), rot.angle() * rot.axis();
    nees += e.dot(r.covariance.ldlt().solve(e));
  }
  return nees / draws;
}

TEST(PoseOptimizer, TheCovarianceIsConsistentOverManyNoiseDraws) {
  // A consistent covariance gives a mean NEES of 6 (6 dof; over 60 draws 6 +- 0.45). A wrong
  // frame or block order in the covariance would be off by orders of magnitude. The outlier
  // rounds drop the 5 % largest good residuals, which leaves the covariance a little optimistic
  // (about 7.6 here); a single round (no trimming) sits nearer 6.
  const double trimmed = meanNees(PoseOptimizerParams{}, 60);
  PoseOptimizerParams one_round;
  one_round.rounds = 1;
  one_round.iterations = 50;
  const double untrimmed = meanNees(one_round, 60);
  std::cout << "mean NEES: " << trimmed << " (4 rounds), " << untrimmed << " (1 round)\n";
  EXPECT_GT(trimmed, 4.0);
  EXPECT_LT(trimmed, 9.0);
  EXPECT_GT(untrimmed, 4.5);
  EXPECT_LT(untrimmed, 7.5);
}

TEST(PoseOptimizer, GrossOutliersAreFlaggedAndTheRobustLossHolds) {
  Scene s = makeScene(200, 0.5, 3);
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> jump(20.0, 60.0);
  std::vector<bool> corrupted(s.obs.size(), false);
  for (std::size_t i = 0; i < s.obs.size(); i += 4) {  // a quarter of them
    s.obs[i].u += jump(rng);
    s.obs[i].v -= jump(rng);
    corrupted[i] = true;
  }
  const PoseOptimizerResult r = optimizePose(s.cam, s.obs, perturbation(0.03, 0.05) * s.truth);
  EXPECT_LT((r.T_cw.inverse().translation() - s.truth.inverse().translation()).norm(), 0.01);
  EXPECT_LT(rotationError(r.T_cw, s.truth), 0.2 * M_PI / 180);
  int flagged = 0, wrongly = 0;
  for (std::size_t i = 0; i < s.obs.size(); ++i) {
    if (corrupted[i] && !r.inlier[i]) ++flagged;
    if (!corrupted[i] && !r.inlier[i]) ++wrongly;
  }
  EXPECT_EQ(flagged, static_cast<int>(std::count(corrupted.begin(), corrupted.end(), true)));
  EXPECT_LT(wrongly, static_cast<int>(s.obs.size() / 20));
}

TEST(PoseOptimizer, OneRoundWithTheOutliersInStillLandsNearTheTruth) {
  // No outlier rounds: only the Huber loss keeps a quarter of gross outliers from pulling it.
  Scene s = makeScene(200, 0.5, 3);
  std::mt19937 rng(34);
  std::uniform_real_distribution<double> jump(20.0, 60.0);
  for (std::size_t i = 0; i < s.obs.size(); i += 4) {
    s.obs[i].u += jump(rng);
    s.obs[i].v -= jump(rng);
  }
  PoseOptimizerParams one_round;
  one_round.rounds = 1;
  one_round.iterations = 50;
  const PoseOptimizerResult r = optimizePose(s.cam, s.obs, perturbation(0.03, 0.05) * s.truth, one_round);
  EXPECT_LT((r.T_cw.inverse().translation() - s.truth.inverse().translation()).norm(), 0.02);
  EXPECT_LT(rotationError(r.T_cw, s.truth), 0.5 * M_PI / 180);
}

TEST(PoseOptimizer, BadInputIsRefused) {
  Scene s = makeScene(20, 0.0, 4);
  s.obs[0].sigma = 0;
  EXPECT_THROW(optimizePose(s.cam, s.obs, s.truth), std::invalid_argument);
  s.obs[0].sigma = 1;
  s.obs[1].u = std::nan("");
  EXPECT_THROW(optimizePose(s.cam, s.obs, s.truth), std::invalid_argument);
}

}  // namespace
}  // namespace dronebee::estimation::slam
