#include "estimation/slam/trajectory_eval.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <Eigen/Geometry>

namespace dronebee::estimation::slam {

Eigen::Isometry3d alignRigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst) {
  if (src.size() != dst.size() || src.size() < 3) throw std::runtime_error("alignment: needs >= 3 point pairs");
  Eigen::Matrix3Xd a(3, src.size()), b(3, dst.size());
  for (std::size_t i = 0; i < src.size(); ++i) {
    a.col(static_cast<Eigen::Index>(i)) = src[i];
    b.col(static_cast<Eigen::Index>(i)) = dst[i];
  }
  Eigen::Isometry3d t;
  t.matrix() = Eigen::umeyama(a, b, false);
  return t;
}

TrajectoryScore scoreTrajectory(const Trajectory& estimate, const Trajectory& gt, double max_dt, double segment_m) {
  TrajectoryScore score;
  score.estimates = static_cast<int>(estimate.poses.size());
  score.lost = static_cast<int>(estimate.lost.size());
  std::vector<StampedPose> truth = gt.poses;
  std::stable_sort(truth.begin(), truth.end(), [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
  std::vector<const StampedPose*> est, ref;
  for (const StampedPose& e : estimate.poses) {
    if (truth.empty()) break;
    const auto it =
        std::lower_bound(truth.begin(), truth.end(), e.t, [](const StampedPose& p, double t) { return p.t < t; });
    const StampedPose* best = nullptr;
    if (it != truth.end()) best = &*it;
    if (it != truth.begin() && (best == nullptr || std::abs(std::prev(it)->t - e.t) <= std::abs(best->t - e.t)))
      best = &*std::prev(it);
    if (best != nullptr && std::abs(best->t - e.t) <= max_dt) {
      est.push_back(&e);
      ref.push_back(best);
    }
  }
  score.matched = static_cast<int>(est.size());
  if (score.matched < 3)
    throw std::runtime_error("trajectory score: only " + std::to_string(score.matched) +
                             " estimates have ground truth within " + std::to_string(max_dt) + " s");
  std::vector<Eigen::Vector3d> src, dst;
  for (std::size_t i = 0; i < est.size(); ++i) {
    src.emplace_back(est[i]->pose.translation());
    dst.emplace_back(ref[i]->pose.translation());
  }
  score.alignment = alignRigid(src, dst);
  std::vector<double> err;
  double sum2 = 0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    err.push_back((score.alignment * src[i] - dst[i]).norm());
    sum2 += err.back() * err.back();
  }
  score.ate_rmse = std::sqrt(sum2 / static_cast<double>(err.size()));
  score.ate_max = *std::max_element(err.begin(), err.end());
  std::vector<double> sorted = err;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  score.ate_median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);

  std::vector<double> along(dst.size(), 0.0);  // true path length up to each matched frame
  for (std::size_t i = 1; i < dst.size(); ++i) along[i] = along[i - 1] + (dst[i] - dst[i - 1]).norm();
  score.path_length = along.back();
  score.segment_m = segment_m > 0 ? segment_m : (score.path_length >= 50.0 ? 10.0 : score.path_length / 5.0);
  double trans = 0, rot = 0;
  if (score.segment_m > 0) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < dst.size(); ++i) {
      j = std::max(j, i + 1);
      while (j < dst.size() && along[j] - along[i] < score.segment_m) ++j;
      if (j >= dst.size()) break;
      const double length = along[j] - along[i];
      const Eigen::Isometry3d rel_gt = ref[i]->pose.inverse() * ref[j]->pose;
      const Eigen::Isometry3d rel_est = est[i]->pose.inverse() * est[j]->pose;
      const Eigen::Isometry3d e = rel_gt.inverse() * rel_est;
      trans += e.translation().norm() / length;
      rot += Eigen::AngleAxisd(e.linear()).angle() * 180.0 / M_PI / length;
      ++score.rpe_segments;
    }
  }
  if (score.rpe_segments > 0) {
    score.rpe_trans_percent = 100.0 * trans / score.rpe_segments;
    score.rpe_rot_deg_per_m = rot / score.rpe_segments;
  }
  return score;
}

}  // namespace dronebee::estimation::slam
