#include "bt_core/decorators/run_once_node.hpp"

namespace dronebee::bt {

NodeStatus RunOnceNode::tick() {
  if (done_) return getInput<bool>("then_skip").value() ? NodeStatus::SKIPPED : result_;
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (isCompleted(s)) {
    done_ = true;
    result_ = s;
    resetChild();
  }
  return s;
}

}  // namespace dronebee::bt
