#include "estimation/slam/pose_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "estimation/slam/stereo_residual.hpp"

namespace dronebee::estimation::slam {
namespace {

PixelObservation pixels(const PoseObservationInput& o) {
  return PixelObservation{o.u, o.v, o.u_right, o.sigma};
}

/// The problem over the inliers around `base`, its delta block at `delta` (6 doubles).
std::unique_ptr<ceres::Problem> buildProblem(const RectifiedGeometry& cam, const std::vector<PoseObservationInput>& obs,
                                             const std::vector<bool>& use, const Eigen::Isometry3d& base,
                                             double* delta) {
  ceres::Problem::Options options;
  auto problem = std::make_unique<ceres::Problem>(options);
  problem->AddParameterBlock(delta, 6);
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (!use[i]) continue;
    const PixelObservation px = pixels(obs[i]);
    problem->AddResidualBlock(PoseOnlyCost::create(cam, px, base, obs[i].point_world),
                              new ceres::HuberLoss(std::sqrt(chi2Bound(px))), delta);
  }
  return problem;
}

}  // namespace

PoseOptimizerResult optimizePose(const RectifiedGeometry& cam, const std::vector<PoseObservationInput>& obs,
                                 const Eigen::Isometry3d& initial, const PoseOptimizerParams& params) {
  for (const PoseObservationInput& o : obs) {
    if (!(o.sigma > 0) || !o.point_world.allFinite() || !std::isfinite(o.u) || !std::isfinite(o.v) ||
        !std::isfinite(o.u_right))
      throw std::invalid_argument("pose optimizer: an observation is not finite or has sigma <= 0");
  }
  if (!initial.matrix().allFinite()) throw std::invalid_argument("pose optimizer: the initial pose is not finite");
  PoseOptimizerResult result;
  result.T_cw = initial;
  result.inlier.assign(obs.size(), true);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = params.iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  auto classify = [&] {
    result.inliers = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const PixelObservation px = pixels(obs[i]);
      result.inlier[i] = chi2(cam, px, result.T_cw * obs[i].point_world) <= chi2Bound(px);
      result.inliers += result.inlier[i] ? 1 : 0;
    }
  };
  for (int round = 0; round < params.rounds; ++round) {
    // Too few left to hold six degrees of freedom: keep the last pose.
    if (std::count(result.inlier.begin(), result.inlier.end(), true) < 3) break;
    double delta[6] = {0, 0, 0, 0, 0, 0};
    auto problem = buildProblem(cam, obs, result.inlier, result.T_cw, delta);
    ceres::Solver::Summary summary;
    ceres::Solve(options, problem.get(), &summary);
    result.T_cw = applyDelta(delta, result.T_cw);
    classify();
  }
  classify();
  if (result.inliers < 3) return result;

  double delta[6] = {0, 0, 0, 0, 0, 0};
  auto problem = buildProblem(cam, obs, result.inlier, result.T_cw, delta);
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{delta, delta}};
  if (!covariance.Compute(blocks, problem.get())) return result;
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> sigma_delta;
  covariance.GetCovarianceBlock(delta, delta, sigma_delta.data());
  // T_cw' = Exp(omega, v) T_cw, so T_wc' = T_wc Exp(-(omega, v)): the camera centre moves by
  // -R_wc v and the world-frame rotation error is -R_wc omega.
  const Eigen::Matrix3d r_wc = result.T_cw.linear().transpose();
  Eigen::Matrix<double, 6, 6> g = Eigen::Matrix<double, 6, 6>::Zero();
  g.block<3, 3>(0, 3) = -r_wc;
  g.block<3, 3>(3, 0) = -r_wc;
  result.covariance = g * sigma_delta * g.transpose();
  result.covariance = 0.5 * (result.covariance + result.covariance.transpose()).eval();
  result.covariance_ok = result.covariance.allFinite();
  return result;
}

}  // namespace dronebee::estimation::slam
