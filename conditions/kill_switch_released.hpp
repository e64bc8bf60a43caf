#pragma once
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS while the ground station's kill switch is not pressed.
class KillSwitchReleased final : public leaf_support::ServiceCondition<KillSwitchReleased> {
 public:
  static constexpr const char* kDescription = "the ground station's kill switch is not pressed";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedKillSwitch;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts() { return {}; }

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
