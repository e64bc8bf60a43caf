#include "bt_core/controls/try_catch_node.hpp"

namespace dronebee::bt {

NodeStatus TryCatchNode::tickCatch() {
  const NodeStatus s = children_.back()->executeTick();
  if (s == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  // the catch block ran to its end: the try block failed, whatever the clean-up returned
  resetChildren();
  current_ = 0;
  in_catch_ = false;
  return NodeStatus::FAILURE;
}

NodeStatus TryCatchNode::tick() {
  if (!isActive(status())) {
    skipped_ = 0;
    in_catch_ = false;
  }
  setStatus(NodeStatus::RUNNING);
  if (in_catch_) return tickCatch();
  const std::size_t tries = children_.size() - 1;
  while (current_ < tries) {
    switch (children_[current_]->executeTick()) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        current_ = 0;
        in_catch_ = true;
        return tickCatch();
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
  const bool all_skipped = skipped_ == tries;
  resetChildren();
  current_ = 0;
  skipped_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void TryCatchNode::halt() {
  // halt() is only called while RUNNING; a catch block already under way is simply halted below
  if (!in_catch_ && getInput<bool>("catch_on_halt").value()) {
    for (std::size_t i = 0; i + 1 < children_.size(); ++i) haltChild(i);
    // one tick of clean-up; a catch child that wants more is halted with the rest
    children_.back()->executeTick();
  }
  current_ = 0;
  skipped_ = 0;
  in_catch_ = false;
  ControlNode::halt();
}

}  // namespace dronebee::bt
