#include "planning/rig_search_planner.hpp"

#include <cmath>

namespace dronebee::planning {

namespace {

bool sameRegion(const services::RigRegion& a, const services::RigRegion& b) {
  return a.face_x == b.face_x && a.y_min == b.y_min && a.y_max == b.y_max && a.z_min == b.z_min && a.z_max == b.z_max;
}

bool sameParams(const services::SearchParams& a, const services::SearchParams& b) {
  return a.standoff == b.standoff && a.altitude_min == b.altitude_min && a.altitude_max == b.altitude_max &&
         a.coverage_goal == b.coverage_goal && a.max_views == b.max_views;
}

services::Pose facingRig(const Eigen::Vector3d& position) {
  services::Pose p;
  p.position = position;  // yaw 0: the rig's face is seen along +x
  return p;
}

}  // namespace

RigSearchPlanner::RigSearchPlanner(ViewModel view, RigSearchPlannerParams params)
    : view_(std::move(view)), params_(params) {}

void RigSearchPlanner::configure(const services::RigRegion& region, const services::SearchParams& params) {
  if (coverage_ && sameRegion(region, region_) && sameParams(params, search_)) return;
  region_ = region;
  search_ = params;
  coverage_ = std::make_unique<RigCoverage>(region, params_.cell);
  views_ = 0;
  ended_.clear();
}

void RigSearchPlanner::observeFrom(const services::Pose& vehicle) {
  if (!coverage_) return;
  coverage_->observe(view_, vehicle);
  ++views_;
}

std::optional<services::Viewpoint> RigSearchPlanner::nextViewpoint(const services::Pose& from) {
  if (!coverage_) return std::nullopt;
  if (coverage_->fraction() >= search_.coverage_goal) {
    ended_ = "covered";
    return std::nullopt;
  }
  if (views_ >= search_.max_views) {
    ended_ = "view limit";
    return std::nullopt;
  }
  const double x = region_.face_x - search_.standoff, step = params_.candidate_step;
  const int ny = static_cast<int>(std::floor((region_.y_max - region_.y_min + 2 * params_.beyond_edge) / step + 1e-9));
  const int nz = static_cast<int>(std::floor((search_.altitude_max - search_.altitude_min) / step + 1e-9));
  std::optional<Eigen::Vector3d> best;
  int best_gain = params_.min_gain_cells - 1;
  double best_distance = 0.0;
  for (int iz = 0; iz <= nz; ++iz) {
    for (int iy = 0; iy <= ny; ++iy) {
      const Eigen::Vector3d p(x, region_.y_min - params_.beyond_edge + iy * step, search_.altitude_min + iz * step);
      const int g = coverage_->gain(view_, facingRig(p));
      const double d = (p - from.position).norm();
      if (g > best_gain || (best && g == best_gain && d < best_distance)) {
        best = p;
        best_gain = g;
        best_distance = d;
      }
    }
  }
  if (!best) {
    ended_ = "nothing more to see";
    return std::nullopt;
  }
  return services::Viewpoint{*best, 0.0};
}

services::SearchStatus RigSearchPlanner::status() const {
  services::SearchStatus s;
  s.started = coverage_ != nullptr;
  s.coverage = coverage_ ? coverage_->fraction() : 0.0;
  s.coverage_goal = search_.coverage_goal;
  s.views = views_;
  s.max_views = search_.max_views;
  s.ended = ended_;
  return s;
}

}  // namespace dronebee::planning
