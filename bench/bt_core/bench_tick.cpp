// Ticking and building trees from XML, on the shapes BehaviorTree.CPP 4.10 was timed on (see the
// bt_core issue): (a) flat Sequence of N sync leaves, (b) ReactiveSequence of 100 conditions
// before a RUNNING action, (c) 100 nested Inverters, (d) Fallback of 100 failing conditions and
// a success, (e) (a) with an input and an output port per leaf, (f) (a) with an observer.
// Every benchmark also reports heap allocations per tick (counted by a global operator new).
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <sstream>

#include "bt_core/factory.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// GCC 12 sees free() called on the result of operator new and warns of a mismatch; here the
// replaced operator new above is malloc(), so free() is its match.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace {

using namespace dronebee::bt;

class Succeed final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};
class Fail final : public ConditionNode {
 public:
  using ConditionNode::ConditionNode;
  static PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return NodeStatus::FAILURE; }
};
class Check final : public ConditionNode {
 public:
  using ConditionNode::ConditionNode;
  static PortsList providedPorts() { return {}; }
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};
class Busy final : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return NodeStatus::RUNNING; }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  void onHalted() override {}
};
/// One input and one output port: out = in + 1.
class Increment final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return {InputPort<int>("in", "value"), OutputPort<int>("out", "value + 1")}; }
  NodeStatus tick() override {
    const int v = getInput<int>("in").value();
    setOutput("out", v + 1);
    return NodeStatus::SUCCESS;
  }
};
class CountingObserver final : public TreeObserver {
 public:
  void onStatusChange(const StatusChange& c) override { changes += c.current == NodeStatus::SUCCESS; }
  std::size_t changes = 0;
};

void registerAll(BehaviorTreeFactory& f) {
  f.registerNodeType<Succeed>("Succeed");
  f.registerNodeType<Fail>("Fail");
  f.registerNodeType<Check>("Check");
  f.registerNodeType<Busy>("Busy");
  f.registerNodeType<Increment>("Increment");
}

std::string wrap(const std::string& body) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"B\"><BehaviorTree ID=\"B\">" + body +
         "</BehaviorTree></root>";
}
std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}
std::string flatSequence(int n) {
  return wrap("<Sequence>" + repeat("<Succeed/>", n) + "</Sequence>");
}
std::string portSequence(int n) {
  std::ostringstream body;
  body << "<Sequence>";
  for (int i = 0; i < n; ++i) body << "<Increment in=\"{k" << i << "}\" out=\"{k" << i + 1 << "}\"/>";
  body << "</Sequence>";
  return wrap(body.str());
}

void runTicks(benchmark::State& state, const std::string& xml, bool observe = false, bool seed_ports = false) {
  BehaviorTreeFactory factory;
  registerAll(factory);
  Tree tree = factory.createTreeFromText(xml);
  if (seed_ports) tree.rootBlackboard()->set("k0", 0);
  CountingObserver observer;
  if (observe) tree.addObserver(observer);
  for (int i = 0; i < 10; ++i) tree.tickOnce();  // steady state
  const std::size_t before = g_allocations.load();
  std::size_t ticks = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.tickOnce());
    ++ticks;
  }
  state.counters["allocs_per_tick"] = static_cast<double>(g_allocations.load() - before) / static_cast<double>(ticks);
  state.counters["nodes"] = static_cast<double>(tree.nodes().size());
  benchmark::DoNotOptimize(observer.changes);
}

void BM_A_FlatSequence(benchmark::State& state) {
  runTicks(state, flatSequence(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_A_FlatSequence)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_B_ReactiveGuards(benchmark::State& state) {
  runTicks(state, wrap("<ReactiveSequence>" + repeat("<Check/>", 100) + "<Busy/></ReactiveSequence>"));
}
BENCHMARK(BM_B_ReactiveGuards)->Unit(benchmark::kMicrosecond);

// tinyxml2 9 refuses documents nested deeper than 100 elements, so the chain of 100 Inverters is
// split in two trees of 50 joined by one SubTree node (101 decorators on the path in all).
void BM_C_NestedInverters(benchmark::State& state) {
  const std::string half = repeat("<Inverter>", 50);
  const std::string close = repeat("</Inverter>", 50);
  runTicks(state, "<root BTCPP_format=\"4\" main_tree_to_execute=\"B\"><BehaviorTree ID=\"B\">" + half +
                      "<SubTree ID=\"Inner\"/>" + close + "</BehaviorTree><BehaviorTree ID=\"Inner\">" + half +
                      "<Succeed/>" + close + "</BehaviorTree></root>");
}
BENCHMARK(BM_C_NestedInverters)->Unit(benchmark::kMicrosecond);

void BM_D_FallbackOfFailures(benchmark::State& state) {
  runTicks(state, wrap("<Fallback>" + repeat("<Fail/>", 100) + "<Succeed/></Fallback>"));
}
BENCHMARK(BM_D_FallbackOfFailures)->Unit(benchmark::kMicrosecond);

void BM_E_PortsPerLeaf(benchmark::State& state) {
  runTicks(state, portSequence(static_cast<int>(state.range(0))), false, true);
}
BENCHMARK(BM_E_PortsPerLeaf)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_F_WithObserver(benchmark::State& state) {
  runTicks(state, flatSequence(static_cast<int>(state.range(0))), true);
}
BENCHMARK(BM_F_WithObserver)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_BuildFlatSequenceFromXml(benchmark::State& state) {
  const std::string xml = flatSequence(static_cast<int>(state.range(0)));
  BehaviorTreeFactory factory;
  registerAll(factory);
  for (auto _ : state) {
    Tree tree = factory.createTreeFromText(xml);
    benchmark::DoNotOptimize(tree.rootNode());
  }
}
BENCHMARK(BM_BuildFlatSequenceFromXml)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The parse alone (tinyxml2 and the document checks), to split the build time above.
void BM_ParseFlatSequenceXml(benchmark::State& state) {
  const std::string xml = flatSequence(static_cast<int>(state.range(0)));
  BehaviorTreeFactory factory;
  for (auto _ : state) {
    factory.clearRegisteredBehaviorTrees();
    factory.registerBehaviorTreeFromText(xml);
  }
}
BENCHMARK(BM_ParseFlatSequenceXml)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
