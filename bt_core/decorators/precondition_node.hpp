#pragma once
#include <memory>

#include "bt_core/control_node.hpp"

namespace dronebee::bt {

class Script;

/// Ticks the child only if the script `if` is true when the child is about to start; otherwise
/// returns `else` (FAILURE by default). Once the child runs, it is not re-checked.
class PreconditionNode final : public DecoratorNode {
 public:
  PreconditionNode(std::string name, NodeConfig config);
  static PortsList providedPorts() {
    return {InputPort<std::string>("if", "condition script"),
            InputPort<NodeStatus>("else", NodeStatus::FAILURE, "status when the condition is false")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  std::shared_ptr<const Script> condition_;
  bool child_running_ = false;
};

}  // namespace dronebee::bt
