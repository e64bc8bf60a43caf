#include "bt_core/controls/if_then_else_node.hpp"

namespace dronebee::bt {

NodeStatus IfThenElseNode::tick() {
  setStatus(NodeStatus::RUNNING);
  if (branch_ == 0) {
    const NodeStatus c = children_[0]->executeTick();
    if (c == NodeStatus::RUNNING) return c;
    if (c == NodeStatus::SUCCESS) {
      branch_ = 1;
    } else if (c == NodeStatus::FAILURE && children_.size() == 3) {
      branch_ = 2;
    } else {
      resetChildren();
      return c;  // FAILURE without an else branch, or a SKIPPED condition
    }
  }
  const NodeStatus s = children_[branch_]->executeTick();
  if (s == NodeStatus::RUNNING) return s;
  resetChildren();
  branch_ = 0;
  return s;
}

NodeStatus WhileDoElseNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus c = children_[0]->executeTick();
  if (c == NodeStatus::RUNNING) return c;
  NodeStatus s = NodeStatus::FAILURE;
  if (c == NodeStatus::SUCCESS) {
    if (children_.size() == 3) haltChild(2);
    s = children_[1]->executeTick();
  } else if (c == NodeStatus::FAILURE) {
    if (children_.size() == 3) {
      haltChild(1);
      s = children_[2]->executeTick();
    }
  } else {
    s = c;  // SKIPPED condition
  }
  if (s == NodeStatus::RUNNING) return s;
  resetChildren();
  return s;
}

}  // namespace dronebee::bt
