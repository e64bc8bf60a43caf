#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks every child from the first on every tick until one succeeds; an earlier child that
/// starts succeeding halts a RUNNING later one. At most one child is RUNNING:
/// when another starts running, the previous one is halted first.
class ReactiveFallbackNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace dronebee::bt
