#pragma once
#include "bt_core/controls/ordered_control_node.hpp"

namespace dronebee::bt {

/// Ticks children in order until one succeeds; a RUNNING child is resumed. FAILURE when all fail.
class FallbackNode final : public OrderedControlNode<NodeStatus::SUCCESS> {
 public:
  using OrderedControlNode::OrderedControlNode;
};

}  // namespace dronebee::bt
