#include "bt_core/actions/builtin_actions.hpp"

#include "bt_core/script/script.hpp"

namespace dronebee::bt {

namespace {
std::shared_ptr<const Script> compileCode(const TreeNode& node) {
  return Script::compile(node.getInput<std::string>("code").value(), *node.blackboard(), &node.config().context->enums);
}
}  // namespace

ScriptNode::ScriptNode(std::string name, NodeConfig config)
    : SyncActionNode(std::move(name), std::move(config)), script_(compileCode(*this)) {}

NodeStatus ScriptNode::tick() {
  script_->evaluate();
  return NodeStatus::SUCCESS;
}

ScriptConditionNode::ScriptConditionNode(std::string name, NodeConfig config)
    : ConditionNode(std::move(name), std::move(config)), script_(compileCode(*this)) {}

NodeStatus ScriptConditionNode::tick() {
  return script_->evaluateBool() ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

SetBlackboardNode::SetBlackboardNode(std::string name, NodeConfig config)
    : SyncActionNode(std::move(name), std::move(config)) {
  const PortBinding* out = binding("output_key");
  target_ = out->entry ? out->entry : &blackboard()->declare(out->text, anyTypeInfo());
}

NodeStatus SetBlackboardNode::tick() {
  const PortBinding* value = binding("value");
  if (value->entry)
    target_->copyFrom(*value->entry);
  else
    target_->setFromText(value->text);
  return NodeStatus::SUCCESS;
}

NodeStatus SleepNode::onStart() {
  const unsigned msec = getInput<unsigned>("msec").value();
  if (msec == 0) return NodeStatus::SUCCESS;
  deadline_ = now() + static_cast<Nanoseconds>(msec) * kNanosPerMilli;
  return NodeStatus::RUNNING;
}

NodeStatus SleepNode::onRunning() {
  return now() >= deadline_ ? NodeStatus::SUCCESS : NodeStatus::RUNNING;
}

}  // namespace dronebee::bt
