#include "estimation/slam/local_mapping.hpp"

#include <algorithm>

#include "estimation/slam/projection_search.hpp"
#include "estimation/slam/triangulation.hpp"

namespace dronebee::estimation::slam {
namespace {

/// The first good keyframe: the map's anchor, never moved nor culled.
int firstKeyFrame(const Map& map) {
  for (int kf = 0; kf < map.keyFrameCount(); ++kf)
    if (!map.keyFrame(kf).bad) return kf;
  return -1;
}

}  // namespace

LocalMapping::LocalMapping(const SlamParams& params, const RectifiedGeometry& camera)
    : params_(params), camera_(camera) {
  validate(params);
}

int LocalMapping::insertKeyFrame(Map& map, const Frame& frame, const Eigen::Isometry3d& T_cw) {
  stats_ = LocalMappingStats{};
  const int kf = map.addKeyFrame(T_cw, frame);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const int p = frame.points[i];
    if (p < 0 || map.point(p).bad) continue;
    map.addObservation(p, kf, static_cast<int>(i));
    map.updateDescriptor(p);
  }
  createStereoPoints(map, kf);

  std::vector<int> window{kf};
  for (const auto& [other, shared] : map.covisible(kf)) {
    if (static_cast<int>(window.size()) >= params_.mapping.ba_window) break;
    window.push_back(other);
  }
  fuse(map, kf, std::vector<int>(window.begin() + 1, window.end()));
  const TriangulationParams tri{params_.tracking.max_hamming < 50 ? params_.tracking.max_hamming : 50, 0.8,
                                params_.tracking.pixel_sigma, params_.front_end.pyramid.scale, 1.0};
  for (std::size_t n = 1; n < window.size() && static_cast<int>(n) <= params_.mapping.triangulation_neighbours; ++n) {
    for (const int p : triangulateBetween(map, kf, window[n], camera_, tri)) recent_points_.push_back(p);
  }
  const int first = firstKeyFrame(map);
  BundleAdjustmentParams ba{params_.mapping.ba_iterations, params_.tracking.pixel_sigma,
                            params_.front_end.pyramid.scale};
  if (window.size() > 1) stats_.ba = bundleAdjust(map, window, {first}, camera_, ba);
  cullPoints(map, kf);
  cullKeyFrames(map, kf, window);
  return kf;
}

void LocalMapping::createStereoPoints(Map& map, int kf) {
  const KeyFrame& k = map.keyFrame(kf);
  const double max_depth = params_.tracking.max_depth_baselines * camera_.baseline;
  const Eigen::Isometry3d T_wc = k.T_cw.inverse();
  for (std::size_t i = 0; i < k.frame.size(); ++i) {
    if (k.frame.points[i] >= 0 || !k.frame.hasStereo(i)) continue;
    const double z = map.keyFrame(kf).frame.depth[i];
    if (z <= 0 || z > max_depth) continue;
    const Eigen::Vector3d p_w = T_wc * backProject(camera_, map.keyFrame(kf).frame, i);
    recent_points_.push_back(map.addPoint(p_w, kf, static_cast<int>(i)));
    ++stats_.new_points;
  }
}

void LocalMapping::fuse(Map& map, int kf, const std::vector<int>& neighbours) {
  std::vector<int> candidates;
  for (const int n : neighbours)
    for (const int p : map.pointsOf(n)) candidates.push_back(p);
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  // Searched on a copy, then written through the map so that both sides of each link agree.
  Frame copy = map.keyFrame(kf).frame;
  const FeatureGrid grid(copy, camera_.width, camera_.height);
  const ProjectionSearchParams search{params_.tracking.refine_radius, params_.tracking.max_hamming,
                                      params_.tracking.ratio, params_.front_end.pyramid.scale,
                                      params_.front_end.pyramid.levels};
  searchByProjection(map, candidates, map.keyFrame(kf).T_cw, camera_, grid, copy, search);
  for (std::size_t i = 0; i < copy.size(); ++i) {
    const int p = copy.points[i];
    if (p < 0 || map.keyFrame(kf).frame.points[i] >= 0) continue;
    map.addObservation(p, kf, static_cast<int>(i));
    map.updateDescriptor(p);
    ++stats_.fused;
  }
}

void LocalMapping::cullPoints(Map& map, int kf) {
  std::vector<int> keep;
  for (const int id : recent_points_) {
    MapPoint& p = map.point(id);
    if (p.bad) continue;
    const int age = kf - p.first_keyframe;
    if (p.foundRatio() < params_.mapping.min_found_ratio || (age >= 2 && p.observations.size() < 2)) {
      map.erasePoint(id);
      ++stats_.culled_points;
    } else if (age < 3) {
      keep.push_back(id);
    }
  }
  recent_points_ = std::move(keep);
}

void LocalMapping::cullKeyFrames(Map& map, int kf, const std::vector<int>& window) {
  const int first = firstKeyFrame(map);
  const int need = params_.mapping.redundant_observers;
  for (const int other : window) {
    if (other == kf || other == first || map.keyFrame(other).bad) continue;
    const std::vector<int> points = map.pointsOf(other);
    if (points.empty()) continue;
    int redundant = 0;
    for (const int p : points) {
      if (static_cast<int>(map.point(p).observations.size()) - 1 >= need) ++redundant;
    }
    if (redundant >= params_.mapping.redundant_ratio * static_cast<double>(points.size())) {
      map.eraseKeyFrame(other);
      ++stats_.culled_keyframes;
    }
  }
}

}  // namespace dronebee::estimation::slam
