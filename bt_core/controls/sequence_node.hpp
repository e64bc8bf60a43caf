#pragma once
#include "bt_core/controls/ordered_control_node.hpp"

namespace dronebee::bt {

/// Ticks children in order; FAILURE resets it to the first child; a RUNNING child is resumed
/// (earlier children are not re-ticked). SUCCESS when all succeed; SKIPPED when all were skipped.
class SequenceNode final : public OrderedControlNode<NodeStatus::FAILURE> {
 public:
  using OrderedControlNode::OrderedControlNode;
};

}  // namespace dronebee::bt
