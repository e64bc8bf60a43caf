#pragma once
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS while the battery's state of charge is above `percent`.
class BatteryAbove final : public leaf_support::ServiceCondition<BatteryAbove> {
 public:
  static constexpr const char* kDescription = "battery state of charge above a threshold";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedBattery;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
