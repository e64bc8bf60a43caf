#pragma once
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS while the gripper's stroke has settled short of closed (GripState::kHolding).
class IsGrasped final : public leaf_support::ServiceCondition<IsGrasped> {
 public:
  static constexpr const char* kDescription = "the jaw holds an apple (stroke stopped short)";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedGripper;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts() { return {}; }

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
