#include "bt_core/decorators/precondition_node.hpp"

#include "bt_core/script/script.hpp"

namespace dronebee::bt {

PreconditionNode::PreconditionNode(std::string name, NodeConfig config)
    : DecoratorNode(std::move(name), std::move(config)) {
  condition_ = Script::compile(getInput<std::string>("if").value(), *blackboard(), &this->config().context->enums);
}

NodeStatus PreconditionNode::tick() {
  if (!child_running_ && !condition_->evaluateBool()) return getInput<NodeStatus>("else").value();
  child_running_ = true;
  setStatus(NodeStatus::RUNNING);
  const NodeStatus s = child_->executeTick();
  if (s != NodeStatus::RUNNING) {
    child_running_ = false;
    if (isCompleted(s)) resetChild();
  }
  return s;
}

}  // namespace dronebee::bt
