#include "bt_core/controls/sequence_with_memory_node.hpp"

namespace dronebee::bt {

NodeStatus SequenceWithMemoryNode::tick() {
  if (!isActive(status())) skipped_ = 0;
  setStatus(NodeStatus::RUNNING);
  const std::size_t n = children_.size();
  while (current_ < n) {
    switch (children_[current_]->executeTick()) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        // keep current_: the failed child is ticked again next time
        for (std::size_t i = current_; i < n; ++i) haltChild(i);
        return NodeStatus::FAILURE;
      case NodeStatus::SKIPPED:
        ++skipped_;
        [[fallthrough]];
      case NodeStatus::SUCCESS:
        ++current_;
        break;
      case NodeStatus::IDLE:
        break;
    }
  }
  const bool all_skipped = skipped_ == n;
  resetChildren();
  current_ = 0;
  skipped_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace dronebee::bt
