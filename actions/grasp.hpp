#pragma once
#include "actions/gripper_action.hpp"

namespace dronebee::actions {

/// Closes the jaw and confirms the grip by the stroke: settled short of closed (kHolding) is
/// SUCCESS, settled fully closed (kClosedEmpty) is FAILURE (nothing caught). Halt or timeout
/// stops the jaw where it is (it neither lets go nor keeps squeezing).
class Grasp final : public LeafAction<Grasp, GripperAction> {
 public:
  static constexpr const char* kDescription = "close the jaw and confirm the grip by stroke";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedGripper;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts() { return {timeoutPort(5.0)}; }

 protected:
  void command() override;
  std::optional<bool> settled(const services::GripperStatus& status, std::string& why) override;
};

}  // namespace dronebee::actions
