#pragma once
#include <cstdint>

#include "bt_core/leaf_nodes.hpp"

namespace dronebee::bt {

/// SUCCESS when the blackboard entry named by `entry` ("{key}" or a plain key name) was written
/// since this node last checked (every write counts, the same value included; the first check
/// sees any earlier write), FAILURE when it was not or has no value. As BT.CPP's WasEntryUpdated.
class WasEntryUpdatedNode final : public SyncActionNode {
 public:
  WasEntryUpdatedNode(std::string name, NodeConfig config);
  static PortsList providedPorts() { return {InputPort<AnyValue>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override;

 private:
  Entry* entry_;
  std::uint64_t seen_ = 0;  // the entry's sequence at the last check; 0: never written
};

}  // namespace dronebee::bt
