#include "bt_core/controls/sequence_node.hpp"

namespace dronebee::bt {

NodeStatus SequenceNode::tick() {
  if (!isActive(status())) skipped_ = 0;
  setStatus(NodeStatus::RUNNING);
  const std::size_t n = children_.size();
  while (current_ < n) {
    switch (children_[current_]->executeTick()) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        current_ = 0;
        return NodeStatus::FAILURE;
      case NodeStatus::SKIPPED:
        ++skipped_;
        [[fallthrough]];
      case NodeStatus::SUCCESS:
        ++current_;
        break;
      case NodeStatus::IDLE:
        break;  // executeTick() never returns IDLE
    }
  }
  const bool all_skipped = skipped_ == n;
  resetChildren();
  current_ = 0;
  skipped_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void SequenceNode::halt() {
  current_ = 0;
  skipped_ = 0;
  ControlNode::halt();
}

}  // namespace dronebee::bt
