#pragma once
#include "bt_core/controls/ordered_control_node.hpp"

namespace dronebee::bt {

/// A Sequence that yields after each child that finished with SUCCESS in the tick it started:
/// it returns RUNNING and asks the tree to tick again at once, so a ReactiveSequence above it
/// re-checks its guards between children (BT.CPP's AsyncSequence). The next tick resumes at the
/// next child; FAILURE and the end of the children behave as in Sequence.
class AsyncSequenceNode final : public OrderedControlNode<NodeStatus::FAILURE, true> {
 public:
  using OrderedControlNode::OrderedControlNode;
};

}  // namespace dronebee::bt
