#pragma once
// Motion-only pose optimisation: the camera pose that minimises the robust (Huber) reprojection
// error of known world points observed in the left image (u, v) and, where stereo-matched, in
// the right one (u_right), solved with Ceres (Levenberg-Marquardt, dense QR: six unknowns).
//
// Outliers are found as the solver goes, in rounds (each from the last round's pose): an
// observation whose squared whitened error exceeds the chi-square 95 % bound (5.99 mono, 7.81
// stereo) leaves the next round, and one that falls back under it returns. The covariance is
// (J^T J)^-1 of the inliers at the optimum (Ceres::Covariance), with the residuals whitened by
// their pixel sigma; it is given for T_world_camera in the EKF's convention: [position (m),
// world-frame rotation error (rad)].
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/slam/stereo_rectifier.hpp"

namespace dronebee::estimation::slam {

struct PoseObservationInput {
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
  double u = 0, v = 0;
  double u_right = -1;  // < 0: left only
  double sigma = 1;     // px
};

struct PoseOptimizerParams {
  int rounds = 4;
  int iterations = 10;  // per round
};

struct PoseOptimizerResult {
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  std::vector<bool> inlier;  // per observation
  int inliers = 0;
  /// Of T_world_camera: [position, world rotation error]; valid only when covariance_ok.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  bool covariance_ok = false;
};

/// Throws std::invalid_argument for a sigma <= 0 or a non-finite input.
PoseOptimizerResult optimizePose(const RectifiedGeometry& camera, const std::vector<PoseObservationInput>& observations,
                                 const Eigen::Isometry3d& initial_T_cw, const PoseOptimizerParams& params = {});

}  // namespace dronebee::estimation::slam
