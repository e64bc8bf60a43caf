#include "bt_core/mock_node.hpp"

#include "bt_core/script/script.hpp"

namespace dronebee::bt {

MockNode::MockNode(std::string name, NodeConfig config, MockBehaviour behaviour)
    : ActionNodeBase(std::move(name), std::move(config)), behaviour_(std::move(behaviour)) {
  if (!behaviour_.script.empty())
    script_ = Script::compile(behaviour_.script, *blackboard(), &this->config().context->enums);
  for (const auto& [port, text] : behaviour_.outputs) {
    const PortBinding* b = binding(port);
    if (!b || b->info->direction == PortDirection::Input)
      throw RuntimeError("mock writes '" + port + "', which is not an output port of " + registrationId());
  }
}

NodeStatus MockNode::complete(NodeStatus result) {
  if (isCompleted(result)) {
    for (const auto& [port, text] : behaviour_.outputs) {
      const PortBinding* b = binding(port);
      if (!b->entry) throw RuntimeError("mock output port '" + port + "' is not bound to a key");
      b->entry->setFromText(text);
    }
    if (script_) script_->evaluate();
  }
  return result;
}

NodeStatus MockNode::tick() {
  if (status() != NodeStatus::RUNNING) {
    ticks_in_activation_ = 0;
    activation_start_ = now();
  }
  ++ticks_in_activation_;
  if (first_tick_ < 0) first_tick_ = now();
  if (behaviour_.switch_after >= 0 && now() - first_tick_ >= behaviour_.switch_after) return complete(behaviour_.then);
  if (!behaviour_.sequence.empty()) {
    const std::size_t i = std::min(sequence_index_, behaviour_.sequence.size() - 1);
    ++sequence_index_;
    return complete(behaviour_.sequence[i]);
  }
  if (behaviour_.running_ticks > 0 && ticks_in_activation_ <= behaviour_.running_ticks) return NodeStatus::RUNNING;
  if (behaviour_.running_time > 0 && now() - activation_start_ < behaviour_.running_time) return NodeStatus::RUNNING;
  return complete(behaviour_.status);
}

NodeStatus UnimplementedNode::tick() {
  throw RuntimeError("node '" + registrationId() +
                     "' is only declared in <TreeNodesModel>: register an implementation or mock it");
}

}  // namespace dronebee::bt
