#pragma once
#include "actions/timed_action.hpp"

namespace dronebee::actions {

/// Climbs to `altitude` above the take-off point (FlightControl::takeOff) and succeeds when the
/// flight controller has finished the climb (phase kFlying). Halt or timeout holds position.
class TakeOff final : public LeafAction<TakeOff> {
 public:
  static constexpr const char* kDescription = "climb to an altitude above the take-off point";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight;
  using LeafAction::LeafAction;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override;
};

}  // namespace dronebee::actions
