#pragma once
// services::RigSearch by greedy next-best-view: after each observation pose, fly to the
// candidate viewpoint (a grid at the standoff, facing the rig) that sees the most cells of the
// region not seen yet, the nearest one on a tie, until the coverage goal is reached, no
// candidate adds anything, or the view limit is spent.
#include <memory>
#include <optional>

#include "planning/rig_coverage.hpp"
#include "planning/view_model.hpp"
#include "services/rig_search.hpp"

namespace dronebee::planning {

struct RigSearchPlannerParams {
  double candidate_step = 0.10;  // m, grid of candidate viewpoints in y and z
  double beyond_edge = 0.30;     // m, candidates reach this far past the region's sides
  double cell = 0.05;            // m, coverage cell
  int min_gain_cells = 4;        // a viewpoint that adds fewer cells is not worth the flight
};

class RigSearchPlanner final : public services::RigSearch {
 public:
  RigSearchPlanner(ViewModel view, RigSearchPlannerParams params = {});

  void configure(const services::RigRegion& region, const services::SearchParams& params) override;
  void observeFrom(const services::Pose& vehicle) override;
  std::optional<services::Viewpoint> nextViewpoint(const services::Pose& from) override;
  services::SearchStatus status() const override;

 private:
  ViewModel view_;
  RigSearchPlannerParams params_;
  services::RigRegion region_;
  services::SearchParams search_;
  std::unique_ptr<RigCoverage> coverage_;  // null until configured
  int views_ = 0;
  std::string ended_;
};

}  // namespace dronebee::planning
