#pragma once
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS while the flight controller reports its current setpoint reached and held: every
/// position axis within `tolerance`, every velocity within 0.10 m/s, for `stable_time`.
class IsHoverStable final : public leaf_support::ServiceCondition<IsHoverStable> {
 public:
  static constexpr const char* kDescription = "the vehicle holds its setpoint within tolerance for the stable time";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFlight;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
