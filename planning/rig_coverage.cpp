#include "planning/rig_coverage.hpp"

#include <algorithm>
#include <cmath>

namespace dronebee::planning {

RigCoverage::RigCoverage(const services::RigRegion& region, double cell, double depth) : region_(region) {
  ny_ = std::max(1, static_cast<int>(std::ceil((region.y_max - region.y_min) / cell - 1e-9)));
  nz_ = std::max(1, static_cast<int>(std::ceil((region.z_max - region.z_min) / cell - 1e-9)));
  const double dy = (region.y_max - region.y_min) / ny_, dz = (region.z_max - region.z_min) / nz_;
  cells_.reserve(static_cast<std::size_t>(ny_) * nz_);
  for (int iz = 0; iz < nz_; ++iz)
    for (int iy = 0; iy < ny_; ++iy)
      cells_.emplace_back(region.face_x - depth, region.y_min + (iy + 0.5) * dy, region.z_min + (iz + 0.5) * dz);
  seen_.assign(cells_.size(), 0);
}

int RigCoverage::observe(const ViewModel& view, const services::Pose& vehicle) {
  int added = 0;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (seen_[i] || !view.sees(vehicle, cells_[i])) continue;
    seen_[i] = 1;
    ++added;
  }
  seen_count_ += added;
  return added;
}

int RigCoverage::gain(const ViewModel& view, const services::Pose& vehicle) const {
  int n = 0;
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (!seen_[i] && view.sees(vehicle, cells_[i])) ++n;
  return n;
}

bool RigCoverage::seenAt(double y, double z) const {
  const double dy = (region_.y_max - region_.y_min) / ny_, dz = (region_.z_max - region_.z_min) / nz_;
  const int iy = static_cast<int>(std::floor((y - region_.y_min) / dy));
  const int iz = static_cast<int>(std::floor((z - region_.z_min) / dz));
  if (iy < 0 || iz < 0 || iy >= ny_ || iz >= nz_) return false;
  return seen_[static_cast<std::size_t>(iz) * ny_ + iy] != 0;
}

}  // namespace dronebee::planning
