#pragma once
#include "bt_core/controls/reactive_control_node.hpp"

namespace dronebee::bt {

/// Ticks every child from the first on every tick, so conditions before a RUNNING action are
/// re-checked (a guard that fails halts the action). At most one child is RUNNING: when another
/// starts running, the previous one is halted first.
class ReactiveSequenceNode final : public ReactiveControlNode<NodeStatus::FAILURE> {
 public:
  using ReactiveControlNode::ReactiveControlNode;
};

}  // namespace dronebee::bt
