#pragma once
// Occupancy of the harvesting rig (trellis wood, leaves, posts, apples) from registered depth
// images, in an OctoMap octree, for two questions the mission asks before the gripper goes in:
// can the camera see this apple (line of sight) and can the jaw travel to it (clearance). OctoMap
// stays behind a pimpl so that this header does not spread it.
//
// Unknown space counts as free: the map is built by looking at the rig, and the approach is
// checked along the direction the camera looked from, so the corridor has been observed.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "services/geometry.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::estimation {

struct OccupancyParams {
  double resolution = 0.02;  // m, voxel edge
  double max_range = 2.0;    // m, depth beyond this is not inserted
  int pixel_stride = 4;      // use every n-th pixel in x and y (the voxels are coarser anyway)
};

class RigOccupancy {
 public:
  explicit RigOccupancy(OccupancyParams params = {});
  ~RigOccupancy();
  RigOccupancy(RigOccupancy&&) noexcept;
  RigOccupancy& operator=(RigOccupancy&&) noexcept;

  /// Rays from the camera through every pixel_stride-th valid depth pixel: free along the ray,
  /// occupied at the end. `camera`: optical frame (x right, y down, z forward) -> world.
  void insertDepth(const services::DepthImage& depth, const services::CameraIntrinsics& k,
                   const services::Pose& camera);
  /// Same with explicit world points seen from `origin` (tests, other sensors).
  void insertPoints(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin);

  bool empty() const;
  std::size_t occupiedLeafCount() const;
  bool isOccupied(const Eigen::Vector3d& p) const;
  /// True when no occupied voxel comes within `clearance` of the segment a-b, ignoring voxels
  /// inside the sphere (ignore_center, ignore_radius): the apple being approached.
  bool isSegmentClear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double clearance,
                      const Eigen::Vector3d& ignore_center, double ignore_radius) const;

  /// OctoMap binary (.bt). Throws std::runtime_error naming the file on failure.
  void save(const std::string& path) const;
  void load(const std::string& path);
  const OccupancyParams& params() const { return params_; }

 private:
  struct Impl;
  OccupancyParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dronebee::estimation
