#pragma once
// The decorators that only map their child's result: Inverter, ForceSuccess, ForceFailure,
// KeepRunningUntilFailure. RUNNING and SKIPPED pass through unchanged.
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

class InverterNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

class ForceSuccessNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

class ForceFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

/// RUNNING while the child succeeds (restarting it each tick); FAILURE when it fails.
class KeepRunningUntilFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override;
};

}  // namespace dronebee::bt
