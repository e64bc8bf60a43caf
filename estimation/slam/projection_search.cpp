#include "estimation/slam/projection_search.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace dronebee::estimation::slam {

FeatureGrid::FeatureGrid(const Frame& frame, int width, int height, int cell)
    : frame_(&frame), cell_(cell), cols_((width + cell - 1) / cell), rows_((height + cell - 1) / cell) {
  cells_.resize(static_cast<std::size_t>(cols_ * rows_));
  const auto& fs = frame.features.features;
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const int cx = std::clamp(static_cast<int>(fs[i].x) / cell_, 0, cols_ - 1);
    const int cy = std::clamp(static_cast<int>(fs[i].y) / cell_, 0, rows_ - 1);
    cells_[static_cast<std::size_t>(cy * cols_ + cx)].push_back(static_cast<int>(i));
  }
}

void FeatureGrid::query(double x, double y, double radius, std::vector<int>& out) const {
  out.clear();
  const int x0 = std::max(0, static_cast<int>(std::floor((x - radius) / cell_)));
  const int x1 = std::min(cols_ - 1, static_cast<int>(std::floor((x + radius) / cell_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((y - radius) / cell_)));
  const int y1 = std::min(rows_ - 1, static_cast<int>(std::floor((y + radius) / cell_)));
  const auto& fs = frame_->features.features;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (const int i : cells_[static_cast<std::size_t>(cy * cols_ + cx)]) {
        const Feature& f = fs[static_cast<std::size_t>(i)];
        if (std::abs(f.x - x) <= radius && std::abs(f.y - y) <= radius) out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

ProjectionSearchStats searchByProjection(const Map& map, const std::vector<int>& point_ids,
                                         const Eigen::Isometry3d& T_cw, const RectifiedGeometry& cam,
                                         const FeatureGrid& grid, Frame& frame, const ProjectionSearchParams& params,
                                         std::vector<bool>* in_view) {
  ProjectionSearchStats stats;
  if (in_view) in_view->assign(point_ids.size(), false);
  std::vector<int> best_dist(frame.size(), INT_MAX);  // the distance of the point holding each new match
  std::vector<bool> taken(frame.size(), false);       // matched before this search
  std::vector<bool> already(static_cast<std::size_t>(map.pointCount()), false);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (frame.points[i] >= 0) {
      taken[i] = true;
      already[static_cast<std::size_t>(frame.points[i])] = true;
    }
  }
  const Eigen::Vector3d centre = T_cw.inverse().translation();
  const double log_scale = std::log(params.scale);
  std::vector<int> candidates;
  for (std::size_t k = 0; k < point_ids.size(); ++k) {
    const MapPoint& p = map.point(point_ids[k]);
    if (p.bad || already[static_cast<std::size_t>(p.id)]) continue;
    double u, v, ur;
    if (!projectStereo(cam, T_cw * p.position, u, v, ur)) continue;
    if (u < 0 || v < 0 || u > cam.width - 1 || v > cam.height - 1) continue;
    ++stats.projected;
    if (in_view) (*in_view)[k] = true;
    const double distance = (p.position - centre).norm();
    const int level = std::clamp(p.level + static_cast<int>(std::lround(std::log(p.distance / distance) / log_scale)),
                                 0, params.levels - 1);
    const double radius = params.radius * std::pow(params.scale, level);
    grid.query(u, v, radius, candidates);
    int best = INT_MAX, second = INT_MAX, best_i = -1;
    for (const int c : candidates) {
      const auto ci = static_cast<std::size_t>(c);
      if (taken[ci]) continue;
      const Feature& f = frame.features.features[ci];
      if (std::abs(f.level - level) > 1) continue;
      if (frame.hasStereo(ci) && std::abs(frame.right_x[ci] - ur) > radius) continue;
      const int h = hamming(p.descriptor, frame.features.descriptors[ci]);
      if (h < best) {
        second = best;
        best = h;
        best_i = c;
      } else if (h < second) {
        second = h;
      }
    }
    if (best_i < 0 || best > params.max_hamming) continue;
    if (second != INT_MAX && best > params.ratio * second) continue;
    const auto bi = static_cast<std::size_t>(best_i);
    if (best >= best_dist[bi]) continue;  // a point with a closer descriptor holds it
    if (frame.points[bi] < 0) ++stats.matched;
    frame.points[bi] = p.id;
    best_dist[bi] = best;
  }
  return stats;
}

}  // namespace dronebee::estimation::slam
