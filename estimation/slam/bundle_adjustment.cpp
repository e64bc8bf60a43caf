#include "estimation/slam/bundle_adjustment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "estimation/slam/stereo_residual.hpp"

namespace dronebee::estimation::slam {
namespace {

PixelObservation observationOf(const KeyFrame& kf, int feature, const BundleAdjustmentParams& params) {
  const auto i = static_cast<std::size_t>(feature);
  const Feature& f = kf.frame.features.features[i];
  PixelObservation o;
  o.u = f.x;
  o.v = f.y;
  o.u_right = kf.frame.hasStereo(i) ? kf.frame.right_x[i] : -1.0;
  o.sigma = params.pixel_sigma * std::pow(params.scale, f.level);
  return o;
}

}  // namespace

BundleAdjustmentStats bundleAdjust(Map& map, const std::vector<int>& window, const std::vector<int>& fixed,
                                   const RectifiedGeometry& cam, const BundleAdjustmentParams& params) {
  BundleAdjustmentStats stats;
  std::set<int> in_window, held(fixed.begin(), fixed.end());
  for (const int kf : window)
    if (!map.keyFrame(kf).bad) in_window.insert(kf);
  if (in_window.empty()) return stats;
  std::set<int> points;
  for (const int kf : in_window)
    for (const int p : map.pointsOf(kf)) points.insert(p);
  std::set<int> all_kfs(in_window);
  for (const int p : points)
    for (const auto& [kf, feature] : map.point(p).observations)
      if (!map.keyFrame(kf).bad && !in_window.count(kf)) {
        all_kfs.insert(kf);
        held.insert(kf);
      }
  bool any_fixed = false;
  for (const int kf : all_kfs) any_fixed = any_fixed || held.count(kf) > 0;
  if (!any_fixed) held.insert(*in_window.begin());

  // Ordered maps: the problem is built in id order, so it is the same problem every run.
  std::map<int, std::array<double, 6>> deltas;
  std::map<int, Eigen::Isometry3d> bases;
  std::map<int, Eigen::Vector3d> positions;
  for (const int kf : all_kfs) {
    deltas[kf] = {0, 0, 0, 0, 0, 0};
    bases[kf] = map.keyFrame(kf).T_cw;
  }
  for (const int p : points) positions[p] = map.point(p).position;

  ceres::Problem problem;
  for (auto& [kf, delta] : deltas) {
    problem.AddParameterBlock(delta.data(), 6);
    if (held.count(kf)) {
      problem.SetParameterBlockConstant(delta.data());
      ++stats.fixed;
    } else {
      ++stats.keyframes;
    }
  }
  for (auto& [p, position] : positions) {
    for (const auto& [kf, feature] : map.point(p).observations) {
      if (!all_kfs.count(kf)) continue;
      const PixelObservation o = observationOf(map.keyFrame(kf), feature, params);
      problem.AddResidualBlock(PosePointCost::create(cam, o, bases[kf]), new ceres::HuberLoss(std::sqrt(chi2Bound(o))),
                               deltas[kf].data(), position.data());
      ++stats.observations;
    }
  }
  stats.points = static_cast<int>(positions.size());
  if (stats.observations == 0) return stats;

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.max_num_iterations = params.iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  stats.initial_cost = summary.initial_cost;
  stats.final_cost = summary.final_cost;

  for (const auto& [kf, delta] : deltas)
    if (!held.count(kf)) map.keyFrame(kf).T_cw = applyDelta(delta.data(), bases[kf]);
  for (const auto& [p, position] : positions) map.point(p).position = position;
  for (const int p : points) {
    // Collected first: erasing an observation edits the map being walked.
    std::vector<int> outliers;
    for (const auto& [kf, feature] : map.point(p).observations) {
      if (!all_kfs.count(kf)) continue;
      const KeyFrame& k = map.keyFrame(kf);
      const PixelObservation o = observationOf(k, feature, params);
      if (chi2(cam, o, k.T_cw * map.point(p).position) > chi2Bound(o)) outliers.push_back(kf);
    }
    for (const int kf : outliers) map.eraseObservation(p, kf);
    stats.outliers += static_cast<int>(outliers.size());
  }
  return stats;
}

}  // namespace dronebee::estimation::slam
