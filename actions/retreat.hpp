#pragma once
#include "actions/fly_to_action.hpp"

namespace dronebee::actions {

/// Pulls straight back, `distance` along -body x at the current height and heading, to detach the
/// grasped apple from its stem. Halt or timeout holds position.
class Retreat final : public LeafAction<Retreat, FlyToAction> {
 public:
  static constexpr const char* kDescription = "pull back along -body x to detach the apple";
  static constexpr conditions::ServiceSet kServices = conditions::kNeedFlight | conditions::kNeedLocalization;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  std::optional<Goal> goal() override;
};

}  // namespace dronebee::actions
