#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Ticks children in order; FAILURE resets it to the first child; a RUNNING child is resumed
/// (earlier children are not re-ticked). SUCCESS when all succeed; SKIPPED when all were skipped.
class SequenceNode : public ControlNode {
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
