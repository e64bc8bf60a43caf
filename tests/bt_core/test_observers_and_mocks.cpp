// Conformance: observers, exceptions with paths, mocks as data, model export, determinism.
#include <chrono>
#include <cstring>
#include <sstream>
#include <string_view>

#include "bt_core/actions/builtin_actions.hpp"
#include "bt_core/decorators/loop_node.hpp"
#include "bt_core/loggers/jsonl_trace_logger.hpp"
#include "bt_core/model_export.hpp"
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

TEST_F(BtTest, ObserversSeeEveryTransitionWithStampUidPathAndId) {
  auto tree = build(R"(<Sequence name="seq"><Probe name="a"/></Sequence>)");
  tick(tree, 20);
  const auto& t = recorder.transitions();
  ASSERT_EQ(t.size(), 4u);  // seq RUNNING, a SUCCESS, a IDLE (reset), seq SUCCESS
  EXPECT_EQ(t[0].path, "Main/seq");
  EXPECT_EQ(t[0].registration_id, "Sequence");
  EXPECT_EQ(t[0].previous, S::IDLE);
  EXPECT_EQ(t[0].current, S::RUNNING);
  EXPECT_EQ(t[1].path, "Main/seq/a");
  EXPECT_EQ(t[1].current, S::SUCCESS);
  EXPECT_EQ(t[2].current, S::IDLE);
  EXPECT_EQ(t[3].current, S::SUCCESS);
  for (const auto& x : t) {
    EXPECT_EQ(x.stamp, fromMillis(20));
    EXPECT_EQ(x.tick, 1u);
  }
  EXPECT_EQ(t[0].uid, 1);
  EXPECT_EQ(t[1].uid, 2);
}

TEST_F(BtTest, TickStartAndEndAreReported) {
  struct Ticks : TreeObserver {
    std::vector<std::string> log;
    void onTickStart(std::uint64_t n, Nanoseconds) override { log.push_back("start" + std::to_string(n)); }
    void onStatusChange(const StatusChange&) override {}
    void onTickEnd(std::uint64_t n, Nanoseconds, NodeStatus s) override {
      log.push_back("end" + std::to_string(n) + std::string(toString(s)));
    }
  } obs;
  auto tree = build(R"(<Async ticks="1"/>)");
  tree.addObserver(obs);
  tick(tree);
  tick(tree);
  EXPECT_EQ(obs.log, (std::vector<std::string>{"start1", "end1RUNNING", "start2", "end2SUCCESS"}));
}

TEST_F(BtTest, AnExceptionInALeafComesOutWithTheFullPath) {
  factory.registerSimpleAction("Explode", [](TreeNode&) -> NodeStatus { throw std::runtime_error("motor 3 failed"); });
  auto tree = build(R"(<Sequence><SubTree ID="Inner" name="inner"/></Sequence>)",
                    R"(<BehaviorTree ID="Inner"><Fallback><Explode name="boom"/></Fallback></BehaviorTree>)");
  try {
    tick(tree);
    FAIL();
  } catch (const NodeError& e) {
    EXPECT_EQ(e.path(), "Main/Sequence/inner/Fallback/boom");
    EXPECT_EQ(e.message(), "motor 3 failed");
  }
}

TEST_F(BtTest, JsonlTraceHasOneLinePerTransition) {
  std::ostringstream out;
  JsonlTraceLogger trace(out);
  auto tree = build(R"(<Sequence><Probe name="a"/></Sequence>)");
  tree.addObserver(trace);
  tick(tree, 1500);
  EXPECT_EQ(trace.linesWritten(), 4u);
  const std::string first = out.str().substr(0, out.str().find('\n'));
  EXPECT_EQ(
      first,
      R"({"t":1.500000000,"t_ns":1500000000,"tick":1,"uid":1,"path":"Main/Sequence","id":"Sequence","prev":"IDLE","status":"RUNNING"})");
}

TEST_F(BtTest, MocksSubstituteByIdWithStatusSequence) {
  auto mocks =
      std::make_shared<MockSet>(MockSet::fromJson(R"({"mocks":[{"id":"Probe","sequence":["FAILURE","SUCCESS"]}]})"));
  factory.setMocks(mocks);
  auto tree = build(R"(<Probe name="p"/>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tick(tree), S::SUCCESS);  // the last status repeats
  EXPECT_EQ(ticks("p"), 0);           // the real node never ran
}

TEST_F(BtTest, MocksRunForTicksOrClockTimeThenWriteOutputsAndRunScripts) {
  factory.registerNodeType<AsyncProbe>("Work", &probes);
  auto mocks = std::make_shared<MockSet>(MockSet::fromJson(R"({"mocks":[
      {"path":"Main/Sequence/first","running_ticks":2,"status":"SUCCESS","script":"done := 1"},
      {"id":"Work","running_ms":100,"status":"FAILURE"}]})"));
  factory.setMocks(mocks);
  auto tree = build(R"(<Sequence><Async name="first"/><Work name="second"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);  // first done; second starts at t=0
  EXPECT_EQ(tree.rootBlackboard()->get<int>("done"), 1);
  EXPECT_EQ(tick(tree, 99), S::RUNNING);
  EXPECT_EQ(tick(tree, 1), S::FAILURE);
}

TEST_F(BtTest, MockOutputsAreConvertedToThePortTypes) {
  factory.registerSimpleAction("Detect", [](TreeNode&) { return S::FAILURE; },
                               {OutputPort<int>("count", "apples seen")});
  factory.setMocks(
      std::make_shared<MockSet>(MockSet::fromJson(R"({"mocks":[{"id":"Detect","outputs":{"count":3}}]})")));
  auto tree = build(R"(<Detect count="{n}"/>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 3);
}

TEST_F(BtTest, MalformedMockFilesAreReportedClearly) {
  EXPECT_THROW(MockSet::fromJson("{"), BuildError);
  EXPECT_THROW(MockSet::fromJson(R"({"mocks":[{"status":"SUCCESS"}]})"), BuildError);  // no id/path
  EXPECT_THROW(MockSet::fromJson(R"({"mocks":[{"id":"X","status":"MAYBE"}]})"), BuildError);
  EXPECT_THROW(MockSet::fromJson(R"({"mocks":[{"id":"X","speed":3}]})"), BuildError);
  try {
    MockSet::fromJson(R"({"mocks":[{"id":"A"},{"id":"B","running_ticks":-1}]})", "m.json");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_NE(std::string(e.what()).find("m.json: mocks[1]"), std::string::npos) << e.what();
  }
}

TEST_F(BtTest, GlobMatchingOfPaths) {
  EXPECT_TRUE(globMatch("Harvest/*/Grasp", "Harvest/Approach/Pick/Grasp"));
  EXPECT_TRUE(globMatch("*Servo", "Main/VisualServo"));
  EXPECT_TRUE(globMatch("Take?ff", "TakeOff"));
  EXPECT_FALSE(globMatch("Harvest/*/Grasp", "Harvest/Grasp"));
  EXPECT_FALSE(globMatch("a*b", "aaaa"));
}

TEST_F(BtTest, ExportedModelsLoadBackAsDeclaredNodes) {
  const std::string models = writeTreeNodesModel(factory, false);
  EXPECT_NE(models.find(R"(<Action ID="Async">)"), std::string::npos) << models;
  EXPECT_NE(models.find(R"(<input_port name="ticks" type="int" default="2">)"), std::string::npos) << models;
  EXPECT_EQ(models.find(R"(ID="Sequence")"), std::string::npos);  // built-ins left out
  EXPECT_NE(writeTreeNodesModel(factory, true).find(R"(<Control ID="Sequence")"), std::string::npos);

  BehaviorTreeFactory other;  // knows none of the probes
  other.allowUnimplementedNodes(true);
  std::string doc = models;
  doc.insert(doc.find("</root>"), R"(<BehaviorTree ID="T"><Async ticks="3"/></BehaviorTree>)");
  EXPECT_NO_THROW(other.createTreeFromText(doc));
  std::string bad = models;
  bad.insert(bad.find("</root>"), R"(<BehaviorTree ID="T"><Async tiks="3"/></BehaviorTree>)");
  EXPECT_THROW(other.createTreeFromText(bad), BuildError);
}

// A leaf with one port of each kind Groot2 shows, and a description.
NodeManifest hoverManifest() {
  NodeManifest m;
  m.id = "Hover";
  m.kind = NodeKind::Action;
  m.description = "hold position & altitude";
  m.ports = {InputPort<double>("altitude", 1.5, "hover altitude [m]"), InputPort<unsigned>("msec", "how long [ms]"),
             OutputPort<std::vector<double>>("path", "the waypoints flown"), BidirectionalPort("memo", "anything"),
             OptionalInputPort<AnyValue>("entry", "an entry to watch")};
  return m;
}

TEST_F(BtTest, ExportedModelsAreWrittenAsBtcppWritesThem) {
  factory.registerBuilder(hoverManifest(), [](const std::string& name, NodeConfig config) {
    return std::make_unique<AlwaysSuccessNode>(name, std::move(config));
  });
  const std::string models = writeTreeNodesModel(factory, false);
  // BT.CPP 4.10's writeTreeNodesModelXML(): no description attribute; the description as
  // metadata after the ports; types as BT::demangle() prints them
  const std::string hover = R"(        <Action ID="Hover">
            <input_port name="altitude" type="double" default="1.5">hover altitude [m]</input_port>
            <input_port name="msec" type="unsigned int">how long [ms]</input_port>
            <output_port name="path" type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;">the waypoints flown</output_port>
            <inout_port name="memo" type="BT::AnyTypeAllowed">anything</inout_port>
            <input_port name="entry" type="BT::Any">an entry to watch</input_port>
            <MetadataFields>
                <Metadata description="hold position &amp; altitude"/>
            </MetadataFields>
        </Action>
)";
  EXPECT_NE(models.find(hover), std::string::npos) << models;
  // the only description= is the metadata's
  EXPECT_EQ(models.find("description="), models.find("<Metadata description=") + std::strlen("<Metadata "));
  EXPECT_EQ(models.rfind("<root BTCPP_format=\"4\">\n    <TreeNodesModel>", 0), 0u) << models;
}

TEST_F(BtTest, ExportedModelTypeNamesAreTheOnesBtcppPrints) {
  EXPECT_EQ(btcppTypeName(typeid(std::string)), "std::string");
  EXPECT_EQ(btcppTypeName(typeid(std::string_view)), "std::string_view");
  EXPECT_EQ(btcppTypeName(typeid(std::chrono::milliseconds)), "std::chrono::milliseconds");
  EXPECT_EQ(btcppTypeName(typeid(double)), "double");
  EXPECT_EQ(btcppTypeName(typeid(int)), "int");
  EXPECT_EQ(btcppTypeName(typeid(bool)), "bool");
  EXPECT_EQ(btcppTypeName(typeid(unsigned)), "unsigned int");
  EXPECT_EQ(btcppTypeName(typeid(NodeStatus)), "BT::NodeStatus");
  EXPECT_EQ(btcppTypeName(typeid(std::vector<double>)), "std::vector<double, std::allocator<double> >");
  EXPECT_EQ(btcppTypeName(typeid(SharedQueue<int>)), "std::shared_ptr<std::deque<int, std::allocator<int> > >");
  // the built-ins, as in the model BT.CPP 4.10 writes for them
  const std::string models = writeTreeNodesModel(factory, true);
  for (const char* line : {
           R"(<input_port name="delay_msec" type="unsigned int")",
           R"(<input_port name="else" type="BT::NodeStatus" default="FAILURE")",
           R"(<input_port name="if_empty" type="BT::NodeStatus" default="SUCCESS")",
           R"(<input_port name="then_skip" type="bool" default="true")",
           R"(<input_port name="code" type="std::string")",
           R"(<input_port name="value" type="BT::AnyTypeAllowed")",
           R"(<input_port name="failure_count" type="int" default="1")",
       })
    EXPECT_NE(models.find(line), std::string::npos) << line << "\n" << models;
}

TEST_F(BtTest, ExportedModelsOfTheBtcpp410BuiltinsHaveBtcppsPorts) {
  const std::string models = writeTreeNodesModel(factory, true);
  for (const char* model : {
           R"(<Control ID="AsyncFallback">)",
           R"(<Control ID="AsyncSequence">)",
           R"(<Control ID="TryCatch">
            <input_port name="catch_on_halt" type="bool" default="false">If true, execute the catch child when the node is halted during the try-block</input_port>)",
           R"(<Decorator ID="SkipUnlessUpdated">
            <input_port name="entry" type="BT::Any">Entry to check</input_port>)",
           R"(<Decorator ID="WaitValueUpdate">
            <input_port name="entry" type="BT::Any">Entry to check</input_port>)",
           R"(<Action ID="WasEntryUpdated">
            <input_port name="entry" type="BT::Any">Entry to check</input_port>)",
           R"(<Action ID="UnsetBlackboard">
            <input_port name="key" type="std::string">Key of the entry to remove</input_port>)",
       })
    EXPECT_NE(models.find(model), std::string::npos) << model << "\n" << models;
}

TEST_F(BtTest, ExportedDescriptionsAndTypesLoadBack) {
  factory.registerBuilder(hoverManifest(), [](const std::string& name, NodeConfig config) {
    return std::make_unique<AlwaysSuccessNode>(name, std::move(config));
  });
  BehaviorTreeFactory other;
  other.registerBehaviorTreeFromText(writeTreeNodesModel(factory, false));
  const NodeManifest* hover = other.manifest("Hover");
  ASSERT_NE(hover, nullptr);
  EXPECT_TRUE(hover->declared_only);
  EXPECT_EQ(hover->description, "hold position & altitude");
  ASSERT_EQ(hover->ports.size(), 5u);
  EXPECT_EQ(hover->ports[0].type, &typeInfoOf<double>());
  EXPECT_EQ(hover->ports[1].type, &typeInfoOf<unsigned>());
  EXPECT_EQ(hover->ports[2].type, &typeInfoOf<std::vector<double>>());
  EXPECT_EQ(hover->ports[3].type, nullptr);  // any type
  EXPECT_EQ(hover->ports[4].type, nullptr);
  // the description attribute older files carry is still read
  BehaviorTreeFactory legacy;
  legacy.registerBehaviorTreeFromText(
      R"(<root BTCPP_format="4"><TreeNodesModel><Action ID="Old" description="from an attribute"/></TreeNodesModel></root>)");
  EXPECT_EQ(legacy.manifest("Old")->description, "from an attribute");
}

TEST_F(BtTest, SameTreeAndClockGiveTheSameTrace) {
  const std::string body = R"(<ReactiveSequence><Flag value="true"/><Timeout msec="300">
      <Sequence><Async name="a" ticks="3"/><Sleep msec="100"/><Async name="b" ticks="2"/></Sequence></Timeout></ReactiveSequence>)";
  auto run = [&]() {
    TransitionRecorder rec;
    auto tree = factory.createTreeFromText(wrap(body));
    tree.addObserver(rec);
    for (int i = 0; i < 30; ++i) {
      clock->advance(fromMillis(20));
      if (tree.tickOnce() != S::RUNNING) break;
    }
    std::vector<std::string> out;
    for (const auto& t : rec.transitions())
      out.push_back(std::to_string(t.stamp - rec.transitions().front().stamp) + t.path +
                    std::string(toString(t.current)));
    return out;
  };
  const auto first = run();
  EXPECT_GT(first.size(), 10u);
  EXPECT_EQ(first, run());
}

}  // namespace
}  // namespace dronebee::bt::testing
