#pragma once
#include "conditions/service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS while the ground station's kill switch is not pressed.
class KillSwitchReleased final : public ServiceCondition<KillSwitchReleased> {
 public:
  static constexpr const char* kDescription = "the ground station's kill switch is not pressed";
  static constexpr ServiceSet kServices = kNeedKillSwitch;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts() { return {}; }

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
