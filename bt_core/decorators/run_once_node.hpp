#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks the child until it completes once; afterwards returns SKIPPED (then_skip=true) or the
/// child's first result. halt() does not re-arm it.
class RunOnceNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<bool>("then_skip", true, "after the first run: SKIPPED (true) or the same result (false)")};
  }

 protected:
  NodeStatus tick() override;

 private:
  bool done_ = false;
  NodeStatus result_ = NodeStatus::IDLE;
};

}  // namespace dronebee::bt
