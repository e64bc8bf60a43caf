#pragma once
#include "bt_core/leaf_nodes.hpp"
#include "leaf_support/sync_service_leaf.hpp"

namespace dronebee::actions {

/// Records what happened to apple `target` in the instance map (FruitMap::markState). `state` is
/// one of seen | targeted | grasped | failed | delivered; a literal that is none of them fails
/// the build. FAILURE for an unknown id. Synchronous.
class MarkTarget final : public leaf_support::ServiceLeaf<MarkTarget, bt::SyncActionNode> {
 public:
  static constexpr const char* kDescription = "record the outcome of an attempt in the instance map";
  static constexpr leaf_support::ServiceSet kServices = leaf_support::kNeedFruitMap;
  MarkTarget(const std::string& name, bt::NodeConfig config, const services::MissionServices& s);
  static bt::PortsList providedPorts();

 protected:
  bt::NodeStatus tick() override;
};

}  // namespace dronebee::actions
