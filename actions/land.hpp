#pragma once
#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Descends at the configured speed (FlightControl::land) and succeeds on touch-down (phase
/// kIdle), at once when already on the ground. A halted Land does NOT stop the descent: landing
/// is the safe state it was asked for, so the land command stays in force (the mission's
/// SafeLanding lands again anyway). A timeout fails the leaf and also leaves the descent going.
class Land final : public LeafAction<Land> {
 public:
  static constexpr const char* kDescription = "descend and touch down (a halt keeps descending)";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts() { return {timeoutPort(30.0)}; }

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override {}  // keep the descent commanded
};

}  // namespace dronebee::actions
