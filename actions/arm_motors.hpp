#pragma once
#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Arms the motors (spin up to idle) and waits for the flight controller to leave kDisarmed.
/// SUCCESS at once when already armed. FAILURE when arming is refused (no state estimate, say)
/// or on timeout. Halt or timeout disarms again (the vehicle is on the ground).
class ArmMotors final : public LeafAction<ArmMotors> {
 public:
  static constexpr const char* kDescription = "arm the motors on the ground";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts() { return {timeoutPort(5.0)}; }

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override;
};

}  // namespace dronebee::actions
