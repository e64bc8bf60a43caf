#pragma once
// Search by projection: map points projected into a frame with a pose guess are matched to the
// frame's features near their projection. A candidate feature must lie within `radius`
// (level-0 px, times the pyramid scale at the point's predicted level) of the projection, on a
// level within one of the predicted level (the level it was made on, shifted by the ratio of
// its distance then and now), and, if it has a stereo match, its right x within the radius of
// the predicted one. The best Hamming distance wins if it is at most max_hamming and under
// ratio x the second best; a feature claimed by two points goes to the closer descriptor.
#include <vector>

#include <Eigen/Geometry>

#include "estimation/slam/frame.hpp"
#include "estimation/slam/map.hpp"

namespace dronebee::estimation::slam {

/// The features of a frame bucketed in square cells, for the radius queries.
class FeatureGrid {
 public:
  FeatureGrid(const Frame& frame, int width, int height, int cell = 16);
  /// Features within `radius` of (x, y) (a square window), in index order.
  void query(double x, double y, double radius, std::vector<int>& out) const;

 private:
  const Frame* frame_;
  int cell_, cols_, rows_;
  std::vector<std::vector<int>> cells_;
};

struct ProjectionSearchParams {
  double radius = 15.0;
  int max_hamming = 70;
  double ratio = 0.9;
  double scale = 1.2;  // the pyramid's
  int levels = 4;
};

struct ProjectionSearchStats {
  int projected = 0;  // points in front of the camera and inside the image
  int matched = 0;
};

/// Matches `point_ids` (skipping bad ones and those already in frame.points) into `frame`,
/// writing frame.points for the features it matches (a feature already matched is not taken).
/// `in_view`, when given, is set per point id index: true if it projected inside the image.
ProjectionSearchStats searchByProjection(const Map& map, const std::vector<int>& point_ids,
                                         const Eigen::Isometry3d& T_cw, const RectifiedGeometry& camera,
                                         const FeatureGrid& grid, Frame& frame, const ProjectionSearchParams& params,
                                         std::vector<bool>* in_view = nullptr);

}  // namespace dronebee::estimation::slam
