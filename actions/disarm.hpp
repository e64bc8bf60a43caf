#pragma once
#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Stops the motors on the ground and waits for phase kDisarmed; SUCCESS at once when already
/// disarmed. FAILURE when refused (still flying) or on timeout. Halt does nothing (there is no
/// motion to stop; a refused disarm left the motors as they were).
class Disarm final : public LeafAction<Disarm> {
 public:
  static constexpr const char* kDescription = "stop the motors on the ground";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts() { return {timeoutPort(3.0)}; }

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override {}
};

}  // namespace dronebee::actions
