#pragma once
#include "actions/fly_to_action.hpp"

namespace dronebee::actions {

/// Flies back to the observation pose: x, y, z and yaw from `observation` (by default
/// {observation_pose}, which Hover writes where it settled and NextViewpoint where to look from
/// next). FAILURE when no observation pose is known (no Hover ran and none was given).
/// Halt or timeout holds position.
class ReturnToHover final : public LeafAction<ReturnToHover, FlyToAction> {
 public:
  static constexpr const char* kDescription = "go back to the observation pose (where Hover settled)";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  std::optional<Goal> goal() override;
};

}  // namespace dronebee::actions
