#include "bt_core/decorators/simple_decorators.hpp"

namespace dronebee::bt {

NodeStatus InverterNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (!isCompleted(s)) return s;
  resetChild();
  return s == NodeStatus::SUCCESS ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
}

NodeStatus ForceSuccessNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (!isCompleted(s)) return s;
  resetChild();
  return NodeStatus::SUCCESS;
}

NodeStatus ForceFailureNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (!isCompleted(s)) return s;
  resetChild();
  return NodeStatus::FAILURE;
}

NodeStatus KeepRunningUntilFailureNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (s == NodeStatus::FAILURE) {
    resetChild();
    return NodeStatus::FAILURE;
  }
  if (s == NodeStatus::SUCCESS) {
    resetChild();
    return NodeStatus::RUNNING;
  }
  return s;
}

}  // namespace dronebee::bt
