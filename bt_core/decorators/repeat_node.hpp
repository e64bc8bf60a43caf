#pragma once
#include "bt_core/control_node.hpp"

namespace dronebee::bt {

/// The loop shared by Repeat (again on SUCCESS) and RetryUntilSuccessful (again on FAILURE): the
/// child runs up to `limit` times while it returns `again`; the other result ends the loop with
/// that result; after `limit` runs the loop ends with `again`. A synchronous child loops within one
/// tick, as in BT.CPP 4 (whose loop runs on while the child completes at once), but at most
/// kMaxCyclesPerTick runs per tick: then the node returns RUNNING and goes on at the next tick,
/// so num_cycles="1000000000" cannot block one tick for seconds (a deliberate difference from
/// BT.CPP, seen only past that many synchronous runs). With limit -1 (forever) one run is made per
/// tick, so an always-`again` child cannot hang the tick (also a difference). SKIPPED passes
/// through, keeping the count. A count below -1 is refused (BT.CPP treats every negative count as
/// "forever").
class CountedLoopNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static constexpr int kMaxCyclesPerTick = 1000;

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
  static PortsList providedPorts() {
    return {InputPort<int>("num_cycles", "repetitions; -1 repeats forever").atLeast(-1)};
  }

 protected:
  NodeStatus tick() override { return loop(getInput<int>("num_cycles").value(), NodeStatus::SUCCESS); }
};

/// Retries the child up to num_attempts times while it fails (SUCCESS stops it).
class RetryNode final : public CountedLoopNode {
 public:
  using CountedLoopNode::CountedLoopNode;
  static PortsList providedPorts() {
    return {InputPort<int>("num_attempts", "attempts; -1 retries forever").atLeast(-1)};
  }

 protected:
  NodeStatus tick() override { return loop(getInput<int>("num_attempts").value(), NodeStatus::FAILURE); }
};

}  // namespace dronebee::bt
