#pragma once
// Decorators that look at the clock. They compare the tree's single clock reading per tick
// (TreeNode::now()) with the time they started: no timer threads, no wall clock.
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Halts the child and returns FAILURE when it is still RUNNING msec after it started. The
/// deadline is checked at each tick before the child is ticked.
class TimeoutNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {InputPort<unsigned>("msec", "time allowed to the child [ms]")}; }

 protected:
  NodeStatus tick() override;

 private:
  Nanoseconds start_ = 0;  // valid while RUNNING
};

/// Waits delay_msec, returning RUNNING, then ticks the child.
class DelayNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() { return {InputPort<unsigned>("delay_msec", "wait before ticking the child [ms]")}; }

 protected:
  NodeStatus tick() override;
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 private:
  bool started_ = false;
  Nanoseconds start_ = 0;
};

}  // namespace dronebee::bt
