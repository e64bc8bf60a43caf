// Conformance: typed ports, literal conversion, blackboard keys and build-time port checks.
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

enum class Mode { Position = 0, Velocity = 1 };

class TypedNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() {
    return {InputPort<int>("count", 1, "an int"),
            InputPort<double>("speed", 0.5, "a double [m/s]"),
            InputPort<std::vector<double>>("point", "0;0;0", "x;y;z [m]"),
            InputPort<Mode>("mode", "Position", "an enum"),
            InputPort<bool>("flag", false, "a bool"),
            OutputPort<int>("doubled", "2 * count"),
            OutputPort<std::string>("summary", "text")};
  }

 protected:
  NodeStatus tick() override {
    const int count = getInput<int>("count").value();
    const auto point = getInput<std::vector<double>>("point").value();
    setOutput("doubled", 2 * count);
    setOutput("summary", std::to_string(point.size()) + (getInput<bool>("flag").value() ? "T" : "F") +
                             std::to_string(static_cast<int>(getInput<Mode>("mode").value())));
    return NodeStatus::SUCCESS;
  }
};

class PortsTest : public BtTest {
 protected:
  PortsTest() {
    factory.registerNodeType<TypedNode>("Typed");
    factory.registerScriptingEnums<Mode>({{"Position", Mode::Position}, {"Velocity", Mode::Velocity}});
  }
};

TEST_F(PortsTest, LiteralsConvertToThePortTypes) {
  auto tree = build(R"(<Typed count="21" point="1.5;2;-3" mode="Velocity" flag="true" doubled="{d}" summary="{s}"/>)");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("d"), 42);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("s"), "3T1");
}

TEST_F(PortsTest, DefaultsApplyWhenAPortIsNotGiven) {
  auto tree = build(R"(<Typed doubled="{d}"/>)");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("d"), 2);
}

TEST_F(PortsTest, ABadLiteralIsABuildErrorAtItsLine) {
  try {
    build("<Sequence>\n<Typed count=\"twelve\"/>\n</Sequence>");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(e.message().find("'count'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("twelve"), std::string::npos) << e.what();
  }
}

TEST_F(PortsTest, AnUnknownEnumNameIsABuildError) {
  EXPECT_THROW(build(R"(<Typed mode="Sideways"/>)"), BuildError);
}

TEST_F(PortsTest, AnUnknownPortIsABuildErrorWithASuggestion) {
  try {
    build(R"(<Typed cuont="3"/>)");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_NE(e.message().find("no port 'cuont'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("did you mean 'count'"), std::string::npos) << e.what();
  }
}

TEST_F(PortsTest, AMissingRequiredInputIsABuildError) {
  try {
    build(R"(<Sequence><Flag name="guard"/></Sequence>)");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_NE(e.message().find("missing required input port 'value'"), std::string::npos) << e.what();
  }
}

TEST_F(PortsTest, TwoPortTypesOnOneKeyAreABuildError) {
  try {
    build(R"(<Sequence><Typed doubled="{x}"/><Typed summary="{x}"/></Sequence>)");
    FAIL();
  } catch (const BuildError& e) {
    EXPECT_NE(e.message().find("{x}"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("int"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("std::string"), std::string::npos) << e.what();
  }
}

TEST_F(PortsTest, AnOutputPortGivenALiteralIsABuildError) {
  EXPECT_THROW(build(R"(<Typed doubled="5"/>)"), BuildError);
}

TEST_F(PortsTest, SameNameRemapUsesThePortNameAsKey) {
  auto tree = build(R"(<Sequence><Script code="count := 4"/><Typed count="{=}" doubled="{=}"/></Sequence>)");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("doubled"), 8);
}

TEST_F(PortsTest, InputsReadFromTheBlackboardAtTickTime) {
  auto tree = build(R"(<Typed count="{c}" doubled="{d}"/>)");
  tree.rootBlackboard()->set("c", 5);
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("d"), 10);
  tree.rootBlackboard()->set("c", 7);
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("d"), 14);
}

TEST_F(PortsTest, ReadingAnUnsetEntryFailsWithAClearMessage) {
  auto tree = build(R"(<Typed count="{never_set}" doubled="{d}"/>)");
  try {
    tick(tree);
    FAIL();
  } catch (const NodeError& e) {
    EXPECT_NE(e.message().find("never_set"), std::string::npos) << e.what();
  }
  ASSERT_FALSE(tree.warnings().empty());
  EXPECT_NE(tree.warnings()[0].find("never_set"), std::string::npos);
}

TEST_F(PortsTest, EntriesCarryASequenceNumberAndTheTickClockStamp) {
  auto tree = build(R"(<Typed count="{c}" doubled="{d}"/>)");
  tree.rootBlackboard()->set("c", 1);
  tick(tree, 250);
  const Entry* d = tree.rootBlackboard()->getEntry("d");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->sequence(), 1u);
  EXPECT_EQ(d->stamp(), fromMillis(250));
  tick(tree, 250);
  EXPECT_EQ(d->sequence(), 2u);
  EXPECT_EQ(d->stamp(), fromMillis(500));
}

TEST_F(PortsTest, TypedEntriesRefuseAnotherType) {
  auto bb = Blackboard::create();
  bb->set("n", 3);
  EXPECT_THROW(bb->set<std::string>("n", "three"), RuntimeError);
  bb->set("n", 4.0);  // an integral real is still an int
  EXPECT_EQ(bb->get<int>("n"), 4);
  EXPECT_THROW(bb->set("n", 4.5), RuntimeError);
}

TEST_F(PortsTest, StringEntriesConvertForTypedReaders) {
  auto tree = build(R"(<Typed count="{c}" doubled="{d}"/>)");
  tree.rootBlackboard()->getEntry("c")->setFromText("6");
  tick(tree);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("d"), 12);
}

TEST_F(PortsTest, LiteralsAreParsedOnceAtBuildTime) {
  auto tree = build(R"(<Typed count="3" doubled="{d}"/>)");
  const PortBinding* b = tree.rootNode()->binding("count");
  ASSERT_NE(b, nullptr);
  ASSERT_TRUE(b->literal);
  EXPECT_EQ(b->literal_type, &typeInfoOf<int>());
}

}  // namespace
}  // namespace dronebee::bt::testing
