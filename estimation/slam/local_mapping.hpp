#pragma once
// Local mapping, run in step with tracking on every new keyframe (so that the same frames give
// the same map, bit for bit; a thread may come later on the drone):
//  1. the keyframe: the frame's tracked points get its observations (and their representative
//     descriptors are chosen again); its stereo features without a point, nearer than
//     max_depth_baselines baselines, become new points;
//  2. fusion: the points of its most covisible keyframes are searched in it by projection (a
//     tight window), so that points seen again get the observations that tie the keyframes;
//     then its features still without a point are triangulated with those of its
//     triangulation_neighbours most covisible keyframes (triangulation.hpp);
//  3. local bundle adjustment of it and its ba_window - 1 most covisible keyframes, the map's
//     first keyframe and those outside the window that see the window's points held fixed;
//  4. culling of the points made in the last three keyframes that are found in fewer than
//     min_found_ratio of the frames they were in view of, or, two keyframes on, still have
//     a single observation; and of the window's keyframes (never the first or the newest)
//     whose points are at least redundant_ratio seen by redundant_observers other keyframes.
#include <vector>

#include <Eigen/Geometry>

#include "estimation/slam/bundle_adjustment.hpp"
#include "estimation/slam/frame.hpp"
#include "estimation/slam/map.hpp"
#include "estimation/slam/slam_params.hpp"

namespace dronebee::estimation::slam {

struct LocalMappingStats {
  int new_points = 0;
  int fused = 0;  // observations added by the fusion
  BundleAdjustmentStats ba;
  int culled_points = 0;
  int culled_keyframes = 0;
};

class LocalMapping {
 public:
  /// Throws std::invalid_argument for bad params.
  LocalMapping(const SlamParams& params, const RectifiedGeometry& camera);

  /// Makes a keyframe of `frame` (tracked at T_cw; frame.points are its matches) and runs the
  /// mapping steps; returns the keyframe's id.
  int insertKeyFrame(Map& map, const Frame& frame, const Eigen::Isometry3d& T_cw);

  const LocalMappingStats& lastStats() const { return stats_; }
  void reset() { recent_points_.clear(); }

 private:
  void createStereoPoints(Map& map, int kf);
  void fuse(Map& map, int kf, const std::vector<int>& neighbours);
  void cullPoints(Map& map, int kf);
  void cullKeyFrames(Map& map, int kf, const std::vector<int>& window);
  SlamParams params_;
  RectifiedGeometry camera_;
  std::vector<int> recent_points_;
  LocalMappingStats stats_;
};

}  // namespace dronebee::estimation::slam
