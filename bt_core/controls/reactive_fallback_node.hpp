#pragma once
#include "bt_core/controls/reactive_control_node.hpp"

namespace dronebee::bt {

/// Ticks every child from the first on every tick until one succeeds; an earlier child that
/// starts succeeding halts a RUNNING later one. At most one child is RUNNING.
class ReactiveFallbackNode final : public ReactiveControlNode<NodeStatus::SUCCESS> {
 public:
  using ReactiveControlNode::ReactiveControlNode;
};

}  // namespace dronebee::bt
