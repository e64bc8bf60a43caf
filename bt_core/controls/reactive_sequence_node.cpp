#include "bt_core/controls/reactive_sequence_node.hpp"

namespace dronebee::bt {

NodeStatus ReactiveSequenceNode::tick() {
  setStatus(NodeStatus::RUNNING);
  bool all_skipped = true;
  const std::size_t n = children_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const NodeStatus s = children_[i]->executeTick();
    all_skipped &= s == NodeStatus::SKIPPED;
    switch (s) {
      case NodeStatus::RUNNING:
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) haltChild(j);
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        return NodeStatus::FAILURE;
      case NodeStatus::SKIPPED:
        haltChild(i);
        break;
      default:
        break;
    }
  }
  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace dronebee::bt
