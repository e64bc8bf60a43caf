#pragma once
// Shared fixture of the bt_core conformance suite: a factory on a SimClock with probe leaves
// whose every tick, start and halt is counted, and a recorder of all transitions.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "bt_core/factory.hpp"
#include "bt_core/loggers/transition_recorder.hpp"

namespace dronebee::bt::testing {

struct Probe {
  int ticks = 0;   // every tick, sync or async
  int starts = 0;  // onStart of async leaves
  int halts = 0;
};
using Probes = std::map<std::string, Probe>;

/// Returns its `result` port (SUCCESS by default) and counts ticks under its name.
class SyncProbe final : public SyncActionNode {
 public:
  SyncProbe(const std::string& name, NodeConfig config, Probes* probes)
      : SyncActionNode(name, std::move(config)), probes_(probes) {}
  static PortsList providedPorts() {
    return {InputPort<NodeStatus>("result", NodeStatus::SUCCESS, "status to return")};
  }

 protected:
  NodeStatus tick() override {
    ++(*probes_)[name()].ticks;
    return getInput<NodeStatus>("result").value();
  }

 private:
  Probes* probes_;
};

/// A condition that is true while its `value` port is true.
class FlagCondition final : public ConditionNode {
 public:
  FlagCondition(const std::string& name, NodeConfig config, Probes* probes)
      : ConditionNode(name, std::move(config)), probes_(probes) {}
  static PortsList providedPorts() { return {InputPort<bool>("value", "the flag")}; }

 protected:
  NodeStatus tick() override {
    ++(*probes_)[name()].ticks;
    return getInput<bool>("value").value() ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  Probes* probes_;
};

/// RUNNING for `ticks` ticks after the start, then `result`.
class AsyncProbe final : public StatefulActionNode {
 public:
  AsyncProbe(const std::string& name, NodeConfig config, Probes* probes)
      : StatefulActionNode(name, std::move(config)), probes_(probes) {}
  static PortsList providedPorts() {
    return {InputPort<int>("ticks", 2, "RUNNING ticks before the result"),
            InputPort<NodeStatus>("result", NodeStatus::SUCCESS, "final status")};
  }

 protected:
  NodeStatus onStart() override {
    auto& p = (*probes_)[name()];
    ++p.ticks;
    ++p.starts;
    remaining_ = getInput<int>("ticks").value();
    return remaining_ <= 0 ? getInput<NodeStatus>("result").value() : NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override {
    ++(*probes_)[name()].ticks;
    return --remaining_ <= 0 ? getInput<NodeStatus>("result").value() : NodeStatus::RUNNING;
  }
  void onHalted() override { ++(*probes_)[name()].halts; }

 private:
  Probes* probes_;
  int remaining_ = 0;
};

class BtTest : public ::testing::Test {
 protected:
  BtTest() {
    factory.setClock(clock);
    factory.registerNodeType<SyncProbe>("Probe", &probes);
    factory.registerNodeType<FlagCondition>("Flag", &probes);
    factory.registerNodeType<AsyncProbe>("Async", &probes);
  }

  /// Builds <BehaviorTree ID="Main"> around `body` (plus optional extra trees after it).
  Tree build(const std::string& body, const std::string& extra = "") {
    tree_holder = factory.createTreeFromText(wrap(body, extra));
    tree_holder.addObserver(recorder);
    return std::move(tree_holder);
  }
  static std::string wrap(const std::string& body, const std::string& extra = "") {
    return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n<BehaviorTree ID=\"Main\">\n" + body +
           "\n</BehaviorTree>\n" + extra + "\n</root>";
  }
  /// Advances the clock by dt_ms, then ticks.
  NodeStatus tick(Tree& tree, double dt_ms = 0) {
    clock->advance(fromMillis(dt_ms));
    return tree.tickOnce();
  }
  int ticks(const std::string& name) { return probes[name].ticks; }
  int halts(const std::string& name) { return probes[name].halts; }

  std::shared_ptr<SimClock> clock = std::make_shared<SimClock>();
  BehaviorTreeFactory factory;
  Probes probes;
  TransitionRecorder recorder;
  Tree tree_holder;
};

}  // namespace dronebee::bt::testing
