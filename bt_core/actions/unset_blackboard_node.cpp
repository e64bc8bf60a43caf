#include "bt_core/actions/unset_blackboard_node.hpp"

namespace dronebee::bt {

NodeStatus UnsetBlackboardNode::tick() {
  // the key is read at each tick: key="{name}" removes the entry whose name `name` holds
  auto key = getInput<std::string>("key");
  if (!key) throw RuntimeError(key.error());
  blackboard()->unset(*key);
  return NodeStatus::SUCCESS;
}

}  // namespace dronebee::bt
