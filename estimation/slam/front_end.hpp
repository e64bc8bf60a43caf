#pragma once
// The SLAM's front end for one camera: image pyramid -> bounded-arc FAST on every level ->
// per-level tile culling -> aggregation over the levels on the level-0 grid -> feature budget
// (the strongest) -> intensity-centroid orientation and steered BRIEF descriptor.
//
// No allocation per frame once warm: every buffer is sized in the constructor (the pyramid) or
// keeps the capacity it reached (corner lists reserved for a dense image up front), and OpenCV
// writes into preallocated destinations (tests/estimation/slam counts allocations to hold us to
// it). One FrontEnd per camera; not thread-safe.
#include <vector>

#include "estimation/slam/bounded_fast.hpp"
#include "estimation/slam/corner_culling.hpp"
#include "estimation/slam/features.hpp"
#include "estimation/slam/image_pyramid.hpp"
#include "estimation/slam/orb_descriptor.hpp"
#include "estimation/slam/slam_params.hpp"

namespace dronebee::estimation::slam {

class FrontEnd {
 public:
  /// Throws std::invalid_argument for bad params or an image too small for the pyramid.
  FrontEnd(const FrontEndParams& params, int width, int height);

  /// All stages on one image; the result is valid until the next call. Throws
  /// std::invalid_argument for an empty image or one of another size.
  const FeatureSet& extract(const ImageView& image);

  // The stages one by one, in this order (what extract() does; the bench times each).
  void buildPyramid(const ImageView& image);
  void detectCorners();
  void describeCorners();

  const FeatureSet& features() const { return features_; }
  const ImagePyramid& pyramid() const { return pyramid_; }
  const FrontEndParams& params() const { return params_; }
  /// Corners found on each level before culling, for the last image (diagnostics).
  std::size_t rawCornerCount(int level) const { return raw_[static_cast<std::size_t>(level)].size(); }

 private:
  FrontEndParams params_;
  ImagePyramid pyramid_;
  BoundedFast fast_;
  OrbDescriptor orb_;
  std::vector<std::vector<Corner>> raw_, culled_;  // per level
  std::vector<int> tile_scratch_;
  std::vector<LevelCorner> kept_;
  FeatureSet features_;
};

}  // namespace dronebee::estimation::slam
