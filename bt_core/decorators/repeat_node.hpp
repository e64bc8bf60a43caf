#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// The loop shared by Repeat (again on SUCCESS) and RetryUntilSuccessful (again on FAILURE): the
/// child runs up to `limit` times while it returns `again`; the other result ends the loop with
/// that result; after `limit` runs the loop ends with `again`. A synchronous child loops within one
/// tick, as in BT.CPP; with limit -1 (forever) one run is made per tick, so an always-`again` child
/// cannot hang the tick (a deliberate difference from BT.CPP). SKIPPED passes through, keeping
/// the count.
class CountedLoopNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus loop(int limit, NodeStatus again);
  void halt() override {
    count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int count_ = 0;
};

/// Runs the child num_cycles times while it succeeds (FAILURE stops it).
class RepeatNode final : public CountedLoopNode {
 public:
  using CountedLoopNode::CountedLoopNode;
  static PortsList providedPorts() { return {InputPort<int>("num_cycles", "repetitions; -1 repeats forever")}; }

 protected:
  NodeStatus tick() override { return loop(getInput<int>("num_cycles").value(), NodeStatus::SUCCESS); }
};

/// Retries the child up to num_attempts times while it fails (SUCCESS stops it).
class RetryNode final : public CountedLoopNode {
 public:
  using CountedLoopNode::CountedLoopNode;
  static PortsList providedPorts() { return {InputPort<int>("num_attempts", "attempts; -1 retries forever")}; }

 protected:
  NodeStatus tick() override { return loop(getInput<int>("num_attempts").value(), NodeStatus::FAILURE); }
};

}  // namespace dronebee::bt
