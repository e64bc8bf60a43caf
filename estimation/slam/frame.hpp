#pragma once
// One rectified stereo frame as tracking and mapping see it: the left image's features, for each
// the right x of its stereo match and the depth it gives (or none), and the map point each
// feature was matched to. A keyframe keeps its frame.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "estimation/slam/features.hpp"
#include "estimation/slam/stereo_rectifier.hpp"

namespace dronebee::estimation::slam {

struct Frame {
  std::int64_t stamp = 0;      // ns
  FeatureSet features;         // left image
  std::vector<float> right_x;  // per feature: level-0 x of the stereo match, < 0 for none
  std::vector<float> depth;    // per feature: m from the stereo match, 0 for none
  std::vector<int> points;     // per feature: map point id, -1 for none

  std::size_t size() const { return features.features.size(); }
  bool hasStereo(std::size_t i) const { return right_x[i] >= 0.0f; }
};

/// A point in camera coordinates projected to the rectified left image and, for the right
/// camera, its x: u_right = u - fx baseline / z. False when the point is not in front (z <= 0).
inline bool projectStereo(const RectifiedGeometry& cam, const Eigen::Vector3d& p_camera, double& u, double& v,
                          double& u_right) {
  if (p_camera.z() <= 1e-6) return false;
  const double inv_z = 1.0 / p_camera.z();
  u = cam.fx * p_camera.x() * inv_z + cam.cx;
  v = cam.fy * p_camera.y() * inv_z + cam.cy;
  u_right = u - cam.fx * cam.baseline * inv_z;
  return true;
}

/// The camera-frame point of feature `i` from its stereo depth (the feature must have one).
inline Eigen::Vector3d backProject(const RectifiedGeometry& cam, const Frame& frame, std::size_t i) {
  const Feature& f = frame.features.features[i];
  const double z = frame.depth[i];
  return Eigen::Vector3d((f.x - cam.cx) * z / cam.fx, (f.y - cam.cy) * z / cam.fy, z);
}

}  // namespace dronebee::estimation::slam
