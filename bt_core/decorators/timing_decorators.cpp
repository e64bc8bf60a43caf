#include "bt_core/decorators/timing_decorators.hpp"

namespace dronebee::bt {

NodeStatus TimeoutNode::tick() {
  const Nanoseconds limit = static_cast<Nanoseconds>(getInput<unsigned>("msec").value()) * kNanosPerMilli;
  if (status() != NodeStatus::RUNNING) {
    start_ = now();
  } else if (now() - start_ >= limit) {
    resetChild();
    return NodeStatus::FAILURE;
  }
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (isCompleted(s)) resetChild();
  return s;
}

NodeStatus DelayNode::tick() {
  const Nanoseconds delay = static_cast<Nanoseconds>(getInput<unsigned>("delay_msec").value()) * kNanosPerMilli;
  if (!started_) {
    started_ = true;
    start_ = now();
  }
  setStatus(NodeStatus::RUNNING);
  if (now() - start_ < delay) return NodeStatus::RUNNING;
  const NodeStatus s = child_->executeTick();
  if (isCompleted(s) || s == NodeStatus::SKIPPED) {
    started_ = false;
    resetChild();
  }
  return s;
}

}  // namespace dronebee::bt
