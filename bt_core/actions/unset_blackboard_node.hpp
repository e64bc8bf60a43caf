#pragma once
#include "bt_core/leaf_nodes.hpp"

namespace dronebee::bt {

/// Removes the entry `key` of this node's own blackboard and returns SUCCESS (also when there is
/// no such entry). As BT.CPP's UnsetBlackboard, only the blackboard's own entries are removed:
/// a key remapped to a parent's entry, or "@key", is left alone. See Blackboard::unset().
class UnsetBlackboardNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {InputPort<std::string>("key", "Key of the entry to remove")}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace dronebee::bt
