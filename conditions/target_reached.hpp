#pragma once
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS when the jaw centre (not the airframe) is within `tolerance` on every world axis of
/// the target apple's fused map position, `standoff` short of it along the heading.
class TargetReached final : public leaf_support::ServiceCondition<TargetReached> {
 public:
  static constexpr const char* kDescription = "the jaw is at the target apple, within tolerance";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedLocalization | leaf_support::kNeedFruitMap;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
