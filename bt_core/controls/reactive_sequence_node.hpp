#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks every child from the first on every tick, so conditions before a RUNNING action are
/// re-checked (a guard that fails halts the action). At most one child is RUNNING:
/// when another starts running, the previous one is halted first.
class ReactiveSequenceNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace dronebee::bt
