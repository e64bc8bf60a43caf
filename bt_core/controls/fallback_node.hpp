#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks children in order until one succeeds; a RUNNING child is resumed. FAILURE when all fail.
class FallbackNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace dronebee::bt
