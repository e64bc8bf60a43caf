#pragma once
// New map points between two keyframes, for what stereo alone does not map (features without a
// stereo match, or beyond max_depth_baselines): the features of `kf` and `other` that observe no
// point are matched by descriptor (Hamming <= max_hamming, ratio test, one to one) where the
// match lies within the chi-square 95 % (1 dof) band of the epipolar line the relative pose
// gives; each match is triangulated (linear, from both normalised rays), and kept when it lies in
// front of both cameras, the rays meet at min_parallax_deg or more, and it reprojects within the
// chi-square 95 % (2 dof) bound in both images.
#include <vector>

#include "estimation/slam/map.hpp"
#include "estimation/slam/stereo_rectifier.hpp"

namespace dronebee::estimation::slam {

struct TriangulationParams {
  int max_hamming = 50;
  double ratio = 0.8;
  double pixel_sigma = 1.0;  // px at level 0
  double scale = 1.2;        // the pyramid's
  double min_parallax_deg = 1.0;
};

/// Triangulates between keyframes `kf` and `other` and adds the points (observed by both) to
/// the map; returns their ids.
std::vector<int> triangulateBetween(Map& map, int kf, int other, const RectifiedGeometry& camera,
                                    const TriangulationParams& params);

}  // namespace dronebee::estimation::slam
