// Conformance: the nodes that look at when a blackboard entry was written (SkipUnlessUpdated,
// WaitValueUpdate, WasEntryUpdated), UnsetBlackboard, and the per-entry sequence they rely on.
#include "bt_core/decorators/subtree_node.hpp"
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

TEST_F(BtTest, EntrySequenceCountsEveryWriteAndStampsItWithTheTickTime) {
  auto tree = build(R"(<Script code="x := 1"/>)");
  const Entry* x = tree.rootBlackboard()->getEntry("x");
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->sequence(), 0u);
  tick(tree, 250);
  EXPECT_EQ(x->sequence(), 1u);
  EXPECT_EQ(x->stamp(), fromMillis(250));
  tick(tree, 250);  // the same value again is still a write
  EXPECT_EQ(x->sequence(), 2u);
  EXPECT_EQ(x->stamp(), fromMillis(500));
  tree.rootBlackboard()->set("x", 7);
  EXPECT_EQ(x->sequence(), 3u);
}

// ---- SkipUnlessUpdated ------------------------------------------------------------------------

TEST_F(BtTest, SkipUnlessUpdatedTicksTheChildOncePerWriteOfTheEntry) {
  auto tree = build(R"(<Sequence><SkipUnlessUpdated entry="{goal}"><Probe name="plan"/></SkipUnlessUpdated>
      <Probe name="after"/></Sequence>)");
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(tick(tree), S::SUCCESS);  // never written: skipped, the Sequence goes on
  EXPECT_EQ(ticks("plan"), 0);
  EXPECT_EQ(ticks("after"), 1);
  bb->set("goal", 3);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("plan"), 1);
  EXPECT_EQ(tick(tree), S::SUCCESS);  // no write since
  EXPECT_EQ(ticks("plan"), 1);
  bb->set("goal", 3);  // the same value, written again
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("plan"), 2);
  EXPECT_EQ(tree.findNode("Main/Sequence/SkipUnlessUpdated")->status(), S::IDLE);
}

TEST_F(BtTest, SkipUnlessUpdatedAcceptsAPlainKeyNameAndReturnsSkipped) {
  auto tree = build(R"(<SkipUnlessUpdated entry="goal"><Probe name="plan"/></SkipUnlessUpdated>)");
  EXPECT_EQ(tick(tree), S::SKIPPED);
  tree.rootBlackboard()->set("goal", std::string("apple"));
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tick(tree), S::SKIPPED);
  EXPECT_EQ(ticks("plan"), 1);
  EXPECT_THROW(build(R"(<SkipUnlessUpdated><Probe/></SkipUnlessUpdated>)"), BuildError);  // entry is required
}

TEST_F(BtTest, SkipUnlessUpdatedKeepsTickingARunningChildWithoutLookingAgain) {
  auto tree = build(R"(<SkipUnlessUpdated entry="{goal}"><Async name="plan" ticks="2"/></SkipUnlessUpdated>)");
  tree.rootBlackboard()->set("goal", 1);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(probes["plan"].starts, 1);
  EXPECT_EQ(tick(tree), S::SKIPPED);
  tree.rootBlackboard()->set("goal", 2);
  EXPECT_EQ(tick(tree), S::RUNNING);  // the completed child was reset: it starts afresh
  EXPECT_EQ(probes["plan"].starts, 2);
  tree.haltTree();  // halting halts the running child (BT.CPP leaves it RUNNING)
  EXPECT_EQ(halts("plan"), 1);
  EXPECT_EQ(tick(tree), S::SKIPPED);  // the write was seen before the halt
}

// ---- WaitValueUpdate --------------------------------------------------------------------------

TEST_F(BtTest, WaitValueUpdateIsRunningUntilTheEntryIsWritten) {
  auto tree = build(R"(<WaitValueUpdate entry="{command}"><Probe name="act"/></WaitValueUpdate>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(ticks("act"), 0);
  tree.rootBlackboard()->set("command", std::string("go"));
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("act"), 1);
  EXPECT_EQ(tick(tree), S::RUNNING);  // waits for the next write
  tree.rootBlackboard()->set("command", std::string("go"));
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("act"), 2);
}

TEST_F(BtTest, WaitValueUpdateSeesAWriteMadeBeforeItsFirstTick) {
  // as in BT.CPP, the first check counts any earlier write as an update
  auto tree = build(R"(<Sequence><Script code="command := 'go'"/>
      <WaitValueUpdate entry="{command}"><Probe name="act" result="FAILURE"/></WaitValueUpdate></Sequence>)");
  EXPECT_EQ(tick(tree), S::FAILURE);  // the child's result passes through
  EXPECT_EQ(ticks("act"), 1);
}

// ---- WasEntryUpdated --------------------------------------------------------------------------

TEST_F(BtTest, WasEntryUpdatedSucceedsOncePerWriteForEachNode) {
  auto tree = build(R"(<Sequence><WasEntryUpdated name="first" entry="{x}"/>
      <WasEntryUpdated name="second" entry="x"/></Sequence>)");
  auto bb = tree.rootBlackboard();
  EXPECT_EQ(tick(tree), S::FAILURE);  // never written
  bb->set("x", 1.5);
  EXPECT_EQ(tick(tree), S::SUCCESS);  // both saw the write: each node keeps its own memory
  EXPECT_EQ(tick(tree), S::FAILURE);
  bb->set("x", 1.5);
  EXPECT_EQ(tick(tree), S::SUCCESS);
}

TEST_F(BtTest, WasEntryUpdatedCountsEveryScriptAssignment) {
  auto tree = build(R"(<Sequence><Script code="x := 1"/><WasEntryUpdated entry="{x}"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tick(tree), S::SUCCESS);  // the same value, assigned again
  auto unwritten = build(R"(<Sequence><WasEntryUpdated entry="{x}"/><Script code="x := 1"/></Sequence>)");
  EXPECT_EQ(tick(unwritten), S::FAILURE);
}

// ---- UnsetBlackboard --------------------------------------------------------------------------

TEST_F(BtTest, UnsetBlackboardRemovesTheEntrySoItMustBeCreatedAgain) {
  auto tree = build(R"(<Sequence><Script code="x := 1"/><UnsetBlackboard key="x"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_FALSE(tree.rootBlackboard()->get<int>("x").has_value());
  auto assign =
      build(R"(<Sequence><Script code="x := 1"/><UnsetBlackboard key="x"/><Script code="x = 2"/></Sequence>)");
  try {
    tick(assign);
    FAIL() << "x = 2 assigned a removed entry";
  } catch (const NodeError& e) {
    EXPECT_NE(e.message().find("does not exist"), std::string::npos) << e.what();
  }
  auto create =
      build(R"(<Sequence><Script code="x := 1"/><UnsetBlackboard key="x"/><Script code="x := 2"/></Sequence>)");
  EXPECT_EQ(tick(create), S::SUCCESS);
  EXPECT_EQ(create.rootBlackboard()->get<int>("x"), 2);
  auto missing = build(R"(<UnsetBlackboard key="never_there"/>)");
  EXPECT_EQ(tick(missing), S::SUCCESS);
}

TEST_F(BtTest, UnsetBlackboardReadsTheKeyFromItsPort) {
  auto tree = build(R"(<Sequence><Script code="x := 1; which := 'x'"/><UnsetBlackboard key="{which}"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_FALSE(tree.rootBlackboard()->get<int>("x").has_value());
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("which"), "x");
}

TEST_F(BtTest, AnEntryWrittenAgainAfterUnsetIsAnUpdate) {
  auto tree = build(R"(<Sequence><UnsetBlackboard key="x"/><WasEntryUpdated entry="{x}"/></Sequence>)");
  auto bb = tree.rootBlackboard();
  bb->set("x", 1);
  EXPECT_EQ(tick(tree), S::FAILURE);  // removed before the check: not found
  bb->set("x", 1);
  EXPECT_EQ(tick(tree), S::FAILURE);
  auto check = build(R"(<Sequence><WasEntryUpdated entry="{x}"/><UnsetBlackboard key="x"/></Sequence>)");
  check.rootBlackboard()->set("x", 1);
  EXPECT_EQ(tick(check), S::SUCCESS);
  check.rootBlackboard()->set("x", 1);  // recreated: the sequence goes on from where it was
  EXPECT_EQ(tick(check), S::SUCCESS);
}

TEST_F(BtTest, UnsetBlackboardLeavesRemappedAndRootEntriesAlone) {
  // as BT.CPP, only the subtree's own entries are removed
  auto tree = build(R"(<Sequence><Script code="x := 1; y := 2"/><SubTree ID="Child" x="{x}"/></Sequence>)",
                    R"(<BehaviorTree ID="Child"><Sequence><Script code="own := 3"/>
      <UnsetBlackboard key="x"/><UnsetBlackboard key="@y"/><UnsetBlackboard key="own"/></Sequence></BehaviorTree>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("x"), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("y"), 2);
  const auto* child = static_cast<const SubTreeNode*>(tree.findNode("Main/Sequence/Child"));
  ASSERT_NE(child, nullptr);
  EXPECT_FALSE(child->subtreeBlackboard()->get<int>("own").has_value());
}

}  // namespace
}  // namespace dronebee::bt::testing
