#pragma once
#include "bt_core/controls/ordered_control_node.hpp"

namespace dronebee::bt {

/// A Fallback that yields after each child that finished with FAILURE in the tick it started:
/// it returns RUNNING and asks the tree to tick again at once, so reactive parents re-check their
/// conditions between attempts (BT.CPP's AsyncFallback). The next tick resumes at the next child;
/// SUCCESS and the end of the children behave as in Fallback.
class AsyncFallbackNode final : public OrderedControlNode<NodeStatus::SUCCESS, true> {
 public:
  using OrderedControlNode::OrderedControlNode;
};

}  // namespace dronebee::bt
