#pragma once
#include "conditions/service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS when the jaw centre (not the airframe) is within `tolerance` on every world axis of
/// the target apple's fused map position, `standoff` short of it along the heading.
class TargetReached final : public ServiceCondition<TargetReached> {
 public:
  static constexpr const char* kDescription = "the jaw is at the target apple, within tolerance";
  static constexpr ServiceSet kServices = kNeedLocalization | kNeedFruitMap;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
