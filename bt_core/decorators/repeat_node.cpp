#include "bt_core/decorators/repeat_node.hpp"

namespace dronebee::bt {

NodeStatus RepeatNode::tick() {
  const int cycles = getInput<int>("num_cycles").value();
  setStatus(NodeStatus::RUNNING);
  while (cycles < 0 || count_ < cycles) {
    switch (child_->executeTick()) {
      case NodeStatus::SUCCESS:
        resetChild();
        if (cycles < 0) return NodeStatus::RUNNING;  // one cycle per tick when forever
        ++count_;
        break;
      case NodeStatus::FAILURE:
        count_ = 0;
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      default:
        return NodeStatus::RUNNING;
    }
  }
  count_ = 0;
  return NodeStatus::SUCCESS;
}

NodeStatus RetryNode::tick() {
  const int attempts = getInput<int>("num_attempts").value();
  setStatus(NodeStatus::RUNNING);
  while (attempts < 0 || count_ < attempts) {
    switch (child_->executeTick()) {
      case NodeStatus::SUCCESS:
        count_ = 0;
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
        resetChild();
        if (attempts < 0) return NodeStatus::RUNNING;  // one attempt per tick when forever
        ++count_;
        break;
      case NodeStatus::SKIPPED:
        return NodeStatus::SKIPPED;  // the attempt counter is kept, as in BT.CPP
      default:
        return NodeStatus::RUNNING;
    }
  }
  count_ = 0;
  return NodeStatus::FAILURE;
}

}  // namespace dronebee::bt
