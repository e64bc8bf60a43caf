#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Two or three children: if the first succeeds, tick the second; if it fails, tick the third
/// (or return FAILURE when there is none). The condition is not re-checked while a branch runs.
class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
  void halt() override {
    branch_ = 0;
    ControlNode::halt();
  }

 private:
  std::size_t branch_ = 0;  // 0: condition not decided yet
};

/// Two or three children, re-checking the condition every tick: while it succeeds tick the
/// second, while it fails tick the third; a change of answer halts the branch that was running.
class WhileDoElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace dronebee::bt
