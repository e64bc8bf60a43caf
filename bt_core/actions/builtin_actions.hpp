#pragma once
// Built-in leaves: AlwaysSuccess, AlwaysFailure, Script, ScriptCondition, SetBlackboard, Sleep.
#include <memory>

#include "bt_core/leaf_nodes.hpp"

namespace dronebee::bt {

class AlwaysSuccessNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

class AlwaysFailureNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override { return NodeStatus::FAILURE; }
};

/// Runs `code`, returns SUCCESS. The script is compiled when the tree is built.
class ScriptNode final : public SyncActionNode {
 public:
  ScriptNode(std::string name, NodeConfig config);
  static PortsList providedPorts() { return {InputPort<std::string>("code", "script to run")}; }

 protected:
  NodeStatus tick() override;

 private:
  std::shared_ptr<const Script> script_;
};

/// SUCCESS if `code` is true, else FAILURE.
class ScriptConditionNode final : public ConditionNode {
 public:
  ScriptConditionNode(std::string name, NodeConfig config);
  static PortsList providedPorts() { return {InputPort<std::string>("code", "condition script")}; }

 protected:
  NodeStatus tick() override;

 private:
  std::shared_ptr<const Script> script_;
};

/// Copies `value` (a literal, or another entry's value when written as {key}) into the entry
/// named by output_key (a plain key name as in BT.CPP, or {key}).
class SetBlackboardNode final : public SyncActionNode {
 public:
  SetBlackboardNode(std::string name, NodeConfig config);
  static PortsList providedPorts() {
    return {InputPort("value", "value to write (literal or {key})"),
            BidirectionalPort("output_key", "name of the entry to write")};
  }

 protected:
  NodeStatus tick() override;

 private:
  Entry* target_ = nullptr;
};

/// RUNNING until msec of clock have passed since it started, then SUCCESS.
class SleepNode final : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts() { return {InputPort<unsigned>("msec", "time to wait [ms]")}; }

 protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override {}

 private:
  Nanoseconds deadline_ = 0;
};

}  // namespace dronebee::bt
