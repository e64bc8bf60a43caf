#pragma once
// Leaves. Synchronous actions and conditions finish within their tick; a StatefulActionNode
// spans ticks (onStart, then onRunning each tick, onHalted if interrupted) and never blocks.
#include <functional>

#include "bt_core/tree_node.hpp"

namespace dronebee::bt {

class ActionNodeBase : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Action;
};

/// An action that completes in one tick: tick() must return SUCCESS or FAILURE.
class SyncActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
};

class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Condition;
};

/// Work that spans ticks. onStart() runs on the first tick, onRunning() on the following ones
/// while RUNNING; onHalted() when a parent interrupts it. None of them may block.
class StatefulActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;

 protected:
  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;

 private:
  NodeStatus tick() final { return status() == NodeStatus::RUNNING ? onRunning() : onStart(); }
  void halt() final { onHalted(); }
};

/// Wraps a callable: factory.registerSimpleAction("Beep", [](TreeNode&) { ... }).
class SimpleActionNode final : public SyncActionNode {
 public:
  using Function = std::function<NodeStatus(TreeNode&)>;
  SimpleActionNode(std::string name, NodeConfig config, Function fn)
      : SyncActionNode(std::move(name), std::move(config)), fn_(std::move(fn)) {}

 private:
  NodeStatus tick() override { return fn_(*this); }
  Function fn_;
};

class SimpleConditionNode final : public ConditionNode {
 public:
  using Function = std::function<NodeStatus(TreeNode&)>;
  SimpleConditionNode(std::string name, NodeConfig config, Function fn)
      : ConditionNode(std::move(name), std::move(config)), fn_(std::move(fn)) {}

 private:
  NodeStatus tick() override { return fn_(*this); }
  Function fn_;
};

}  // namespace dronebee::bt
