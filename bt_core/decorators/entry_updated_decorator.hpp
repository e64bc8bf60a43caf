#pragma once
// The logic shared by SkipUnlessUpdated and WaitValueUpdate (one class in BT.CPP,
// EntryUpdatedDecorator): the child is ticked only when the blackboard entry named by `entry`
// was written since this node last looked (every write counts, the same value included).
#include <cstdint>

#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks the child when `entry` ("{key}" or a plain key name) was written since the previous
/// check, and keeps ticking it while it is RUNNING without looking again. Otherwise, and while the
/// entry has no value (never written, or removed by UnsetBlackboard), returns `if_not_updated`.
/// Unlike BT.CPP, halting the node also halts a running child, and a child that completed is
/// reset, so the next update starts it afresh.
class EntryUpdatedDecorator : public DecoratorNode {
 public:
  EntryUpdatedDecorator(std::string name, NodeConfig config, NodeStatus if_not_updated);
  static PortsList providedPorts() { return {InputPort<AnyValue>("entry", "Entry to check")}; }

 protected:
  NodeStatus tick() override;
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  Entry* entry_;
  std::uint64_t seen_ = 0;  // the entry's sequence at the last check; 0: never written
  bool child_running_ = false;
  NodeStatus if_not_updated_;
};

/// The entry a node's `entry` port names: the bound {key}, or the plain key name resolved in the
/// node's blackboard (without making the key exist, as BT.CPP does not create it either).
Entry& watchedEntry(const TreeNode& node);

}  // namespace dronebee::bt
