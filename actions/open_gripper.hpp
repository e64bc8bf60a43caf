#pragma once
#include "actions/gripper_action.hpp"

namespace dronebee::actions {

/// Opens the jaw fully and succeeds when the stroke feedback settles open (GripState::kOpen).
/// Halt or timeout stops the jaw where it is.
class OpenGripper : public LeafAction<OpenGripper, GripperAction> {
 public:
  static constexpr const char* kDescription = "open the jaw fully (confirmed by stroke feedback)";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedGripper;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts() { return {timeoutPort(5.0)}; }

 protected:
  void command() override;
  std::optional<bool> settled(const services::GripperStatus& status, std::string& why) override;
};

}  // namespace dronebee::actions
