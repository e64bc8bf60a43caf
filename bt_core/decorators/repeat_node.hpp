#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// Runs the child num_cycles times while it succeeds (FAILURE stops it). A synchronous child
/// repeats within one tick, as in BT.CPP; with num_cycles=-1 (forever) one cycle is run per tick,
/// so an always-succeeding child cannot hang the tick (a deliberate difference from BT.CPP).
class RepeatNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<int>("num_cycles", "repetitions; -1 repeats forever")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override {
    count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int count_ = 0;
};

/// Retries the child up to num_attempts times while it fails (-1: forever, one attempt per tick).
class RetryNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts() {
    return {InputPort<int>("num_attempts", "attempts; -1 retries forever")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override {
    count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int count_ = 0;
};

}  // namespace dronebee::bt
