#pragma once
// Scores an estimated trajectory against ground truth, as the TUM RGB-D tools do: each estimate
// is associated with the ground-truth pose nearest in time (within max_dt), one rigid SE(3)
// alignment (Umeyama/Horn without scale: a stereo rig is metric) maps the estimated positions
// onto the true ones, and
//  - ATE: the RMSE (and median, max) of the aligned position errors;
//  - RPE: over each pair of associated frames `segment_m` of true path apart, the relative
//    pose error (T_gt_i^-1 T_gt_j)^-1 (T_est_i^-1 T_est_j): its translation per metre of
//    segment (percent) and its rotation per metre (deg/m), averaged over the segments.
#include <vector>

#include <Eigen/Geometry>

#include "estimation/slam/trajectory_io.hpp"

namespace dronebee::estimation::slam {

struct TrajectoryScore {
  int estimates = 0;                                 // poses in the estimate
  int matched = 0;                                   // associated with ground truth
  int lost = 0;                                      // frames the estimate marks lost
  double ate_rmse = 0, ate_median = 0, ate_max = 0;  // m
  double path_length = 0;                            // m, of the matched ground truth
  double segment_m = 0;                              // the RPE segment used
  int rpe_segments = 0;
  double rpe_trans_percent = 0;                                 // translation error per metre travelled, %
  double rpe_rot_deg_per_m = 0;                                 // rotation error per metre travelled, deg/m
  Eigen::Isometry3d alignment = Eigen::Isometry3d::Identity();  // estimate -> ground truth
};

/// The rigid transform T minimising sum |T src_i - dst_i|^2 (no scale). Needs >= 3 points.
Eigen::Isometry3d alignRigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst);

/// `segment_m` <= 0: 10 m, or a fifth of the path when it is shorter than 50 m. Throws
/// std::runtime_error when fewer than 3 estimates match.
TrajectoryScore scoreTrajectory(const Trajectory& estimate, const Trajectory& ground_truth, double max_dt = 0.02,
                                double segment_m = 0.0);

}  // namespace dronebee::estimation::slam
