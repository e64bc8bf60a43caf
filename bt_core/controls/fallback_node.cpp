#include "bt_core/controls/fallback_node.hpp"

namespace dronebee::bt {

NodeStatus FallbackNode::tick() {
  if (!isActive(status())) skipped_ = 0;
  setStatus(NodeStatus::RUNNING);
  const std::size_t n = children_.size();
  while (current_ < n) {
    switch (children_[current_]->executeTick()) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        resetChildren();
        current_ = 0;
        return NodeStatus::SUCCESS;
      case NodeStatus::SKIPPED:
        ++skipped_;
        [[fallthrough]];
      case NodeStatus::FAILURE:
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
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

void FallbackNode::halt() {
  current_ = 0;
  skipped_ = 0;
  ControlNode::halt();
}

}  // namespace dronebee::bt
