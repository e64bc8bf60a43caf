#pragma once
// Which part of the harvesting region the camera has looked at: the region's face cut into
// square cells, each marked once a view saw its centre (ViewModel). Cells are sampled a little
// in front of the face, where apples hang.
#include <vector>

#include "planning/view_model.hpp"
#include "services/rig_search.hpp"

namespace dronebee::planning {

class RigCoverage {
 public:
  /// `cell`: edge of a cell (m); `depth`: how far in front of the face cells are sampled (m).
  RigCoverage(const services::RigRegion& region, double cell = 0.05, double depth = 0.05);

  /// Marks the cells seen from `vehicle`; returns how many were new.
  int observe(const ViewModel& view, const services::Pose& vehicle);
  /// How many cells not yet seen `vehicle` would see.
  int gain(const ViewModel& view, const services::Pose& vehicle) const;
  double fraction() const { return cells_.empty() ? 1.0 : static_cast<double>(seen_count_) / cells_.size(); }
  int cellCount() const { return static_cast<int>(cells_.size()); }
  int seenCount() const { return seen_count_; }
  /// Whether the cell holding `point` (y, z on the face) has been seen; false outside the region.
  bool seenAt(double y, double z) const;

 private:
  services::RigRegion region_;
  int ny_ = 0, nz_ = 0;
  std::vector<Eigen::Vector3d> cells_;  // centres, world
  std::vector<char> seen_;
  int seen_count_ = 0;
};

}  // namespace dronebee::planning
