#pragma once
// Local bundle adjustment: the poses of a window of keyframes and the points they observe,
// refined together on the robust (Huber) stereo / left-only reprojection error of every
// observation of those points, with the keyframes outside the window that also see them held
// fixed (they anchor the window to the rest of the map), solved with Ceres (Levenberg-Marquardt,
// dense Schur complement, one thread: deterministic). Afterwards the observations whose
// whitened error is over the chi-square 95 % bound, or whose point is behind the camera, are
// erased from the map.
#include <vector>

#include "estimation/slam/map.hpp"
#include "estimation/slam/stereo_rectifier.hpp"

namespace dronebee::estimation::slam {

struct BundleAdjustmentParams {
  int iterations = 10;
  double pixel_sigma = 1.0;  // px at level 0
  double scale = 1.2;        // the pyramid's: sigma at level l is pixel_sigma scale^l
};

struct BundleAdjustmentStats {
  int keyframes = 0;  // optimised
  int fixed = 0;      // held fixed
  int points = 0;
  int observations = 0;
  int outliers = 0;  // observations erased afterwards
  double initial_cost = 0, final_cost = 0;
};

/// Optimises the keyframes of `window` that are not in `fixed` and every good point they
/// observe. When nothing would be fixed (no keyframe outside the window sees the points and
/// `fixed` is empty), the window's first keyframe is, so that the problem has no free gauge.
BundleAdjustmentStats bundleAdjust(Map& map, const std::vector<int>& window, const std::vector<int>& fixed,
                                   const RectifiedGeometry& camera, const BundleAdjustmentParams& params);

}  // namespace dronebee::estimation::slam
