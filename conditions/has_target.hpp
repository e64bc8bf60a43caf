#pragma once
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::conditions {

/// SUCCESS when `target` holds an id the instance map still knows and has not finished with
/// (state seen or targeted); FAILURE when the key is unset, the id unknown, or the apple was
/// already grasped, delivered or given up.
class HasTarget final : public leaf_support::ServiceCondition<HasTarget> {
 public:
  static constexpr const char* kDescription = "a target is chosen and the instance map still has it";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFruitMap;
  using ServiceLeaf::ServiceLeaf;
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::conditions
