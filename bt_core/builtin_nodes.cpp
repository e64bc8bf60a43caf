// The built-in nodes of BT.CPP v4, registered under their BT.CPP IDs.
#include "bt_core/actions/builtin_actions.hpp"
#include "bt_core/actions/unset_blackboard_node.hpp"
#include "bt_core/actions/was_entry_updated_node.hpp"
#include "bt_core/controls/async_fallback_node.hpp"
#include "bt_core/controls/async_sequence_node.hpp"
#include "bt_core/controls/fallback_node.hpp"
#include "bt_core/controls/if_then_else_node.hpp"
#include "bt_core/controls/parallel_all_node.hpp"
#include "bt_core/controls/parallel_node.hpp"
#include "bt_core/controls/reactive_fallback_node.hpp"
#include "bt_core/controls/reactive_sequence_node.hpp"
#include "bt_core/controls/sequence_node.hpp"
#include "bt_core/controls/sequence_with_memory_node.hpp"
#include "bt_core/controls/switch_node.hpp"
#include "bt_core/controls/try_catch_node.hpp"
#include "bt_core/decorators/loop_node.hpp"
#include "bt_core/decorators/precondition_node.hpp"
#include "bt_core/decorators/repeat_node.hpp"
#include "bt_core/decorators/run_once_node.hpp"
#include "bt_core/decorators/simple_decorators.hpp"
#include "bt_core/decorators/skip_unless_updated_node.hpp"
#include "bt_core/decorators/timing_decorators.hpp"
#include "bt_core/decorators/wait_value_update_node.hpp"
#include "bt_core/factory.hpp"

namespace dronebee::bt {

namespace {
template <class T, class = void>
struct HasCheck : std::false_type {};
template <class T>
struct HasCheck<T, std::void_t<decltype(&T::checkLiterals)>> : std::true_type {};

template <class T>
void add(BehaviorTreeFactory& f, const std::string& id, const std::string& description, int min_children = -1,
         int max_children = -1) {
  NodeManifest m;
  m.id = id;
  m.kind = T::kKind;
  m.ports = T::providedPorts();
  m.description = description;
  m.builtin = true;
  m.min_children = min_children;
  m.max_children = max_children;
  if constexpr (HasCheck<T>::value) m.check = &T::checkLiterals;
  f.registerBuilder(std::move(m), [](const std::string& name, NodeConfig config) {
    return std::make_unique<T>(name, std::move(config));
  });
}
}  // namespace

void registerBuiltinNodes(BehaviorTreeFactory& f) {
  add<SequenceNode>(f, "Sequence", "ticks children in order until one fails");
  add<SequenceWithMemoryNode>(f, "SequenceWithMemory", "a Sequence that resumes at the failed child");
  add<ReactiveSequenceNode>(f, "ReactiveSequence", "re-ticks every child from the first on each tick");
  add<FallbackNode>(f, "Fallback", "ticks children in order until one succeeds");
  add<ReactiveFallbackNode>(f, "ReactiveFallback", "re-ticks every child from the first on each tick");
  add<AsyncSequenceNode>(f, "AsyncSequence", "a Sequence yielding after each child that succeeded at once");
  add<AsyncFallbackNode>(f, "AsyncFallback", "a Fallback that yields after each child that failed at once");
  add<ParallelNode>(f, "Parallel", "ticks all children, with success/failure thresholds");
  add<ParallelAllNode>(f, "ParallelAll", "ticks all children until every one has finished");
  add<IfThenElseNode>(f, "IfThenElse", "if child 1 succeeds tick child 2, else child 3", 2, 3);
  add<WhileDoElseNode>(f, "WhileDoElse", "while child 1 succeeds tick child 2, else child 3", 2, 3);
  add<TryCatchNode>(f, "TryCatch", "a Sequence of all but the last child; if it fails, the last child", 2);
  add<SwitchNode<2>>(f, "Switch2", "ticks the child whose case matches `variable`", 3, 3);
  add<SwitchNode<3>>(f, "Switch3", "ticks the child whose case matches `variable`", 4, 4);
  add<SwitchNode<4>>(f, "Switch4", "ticks the child whose case matches `variable`", 5, 5);
  add<SwitchNode<5>>(f, "Switch5", "ticks the child whose case matches `variable`", 6, 6);
  add<SwitchNode<6>>(f, "Switch6", "ticks the child whose case matches `variable`", 7, 7);

  add<InverterNode>(f, "Inverter", "swaps SUCCESS and FAILURE");
  add<ForceSuccessNode>(f, "ForceSuccess", "SUCCESS whenever the child completes");
  add<ForceFailureNode>(f, "ForceFailure", "FAILURE whenever the child completes");
  add<RepeatNode>(f, "Repeat", "repeats the child num_cycles times while it succeeds");
  add<RetryNode>(f, "RetryUntilSuccessful", "retries the child up to num_attempts times");
  add<KeepRunningUntilFailureNode>(f, "KeepRunningUntilFailure", "RUNNING until the child fails");
  add<TimeoutNode>(f, "Timeout", "halts the child after msec");
  add<DelayNode>(f, "Delay", "waits delay_msec before ticking the child");
  add<RunOnceNode>(f, "RunOnce", "ticks the child to completion only once");
  add<PreconditionNode>(f, "Precondition", "ticks the child only if the script is true");
  add<SkipUnlessUpdatedNode>(f, "SkipUnlessUpdated", "ticks the child only if the entry was written since");
  add<WaitValueUpdateNode>(f, "WaitValueUpdate", "RUNNING until the entry is written, then ticks the child");
  add<LoopNode<int>>(f, "LoopInt", "ticks the child once per value of an int queue");
  add<LoopNode<double>>(f, "LoopDouble", "ticks the child once per value of a double queue");
  add<LoopNode<std::string>>(f, "LoopString", "ticks the child once per value of a string queue");
  add<LoopNode<bool>>(f, "LoopBool", "ticks the child once per value of a bool queue");

  add<AlwaysSuccessNode>(f, "AlwaysSuccess", "returns SUCCESS");
  add<AlwaysFailureNode>(f, "AlwaysFailure", "returns FAILURE");
  add<ScriptNode>(f, "Script", "runs a script; SUCCESS");
  add<ScriptConditionNode>(f, "ScriptCondition", "SUCCESS if the script is true");
  add<SetBlackboardNode>(f, "SetBlackboard", "writes a value into a blackboard entry");
  add<SleepNode>(f, "Sleep", "RUNNING for msec of clock time, then SUCCESS");
  add<UnsetBlackboardNode>(f, "UnsetBlackboard", "removes a blackboard entry");
  add<WasEntryUpdatedNode>(f, "WasEntryUpdated", "SUCCESS if the entry was written since the last check");
}

}  // namespace dronebee::bt
