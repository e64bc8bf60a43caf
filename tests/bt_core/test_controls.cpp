// Conformance: control nodes behave as in BehaviorTree.CPP v4.
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

TEST_F(BtTest, SequenceSucceedsWhenAllChildrenSucceedAndResetsThem) {
  auto tree = build(R"(<Sequence><Probe name="a"/><Probe name="b"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("a"), 1);
  EXPECT_EQ(ticks("b"), 1);
  EXPECT_EQ(tree.rootNode()->status(), S::SUCCESS);  // the root keeps its result
  for (const auto* n : tree.rootNode()->children()) EXPECT_EQ(n->status(), S::IDLE) << n->path();
}

TEST_F(BtTest, SequenceStopsAtFailureAndRestartsFromFirstChild) {
  auto tree = build(R"(<Sequence><Probe name="a"/><Probe name="b" result="FAILURE"/><Probe name="c"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("a"), 2);
  EXPECT_EQ(ticks("c"), 0);
}

TEST_F(BtTest, SequenceResumesRunningChildWithoutRetickingEarlierOnes) {
  auto tree = build(R"(<Sequence><Probe name="a"/><Async name="b" ticks="2"/><Probe name="c"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("a"), 1);
  EXPECT_EQ(ticks("b"), 3);
  EXPECT_EQ(ticks("c"), 1);
}

TEST_F(BtTest, SequenceOfSkippedChildrenIsSkipped) {
  auto tree = build(R"(<Sequence><Probe name="a" _skipIf="true"/><Probe name="b" _skipIf="true"/></Sequence>)");
  EXPECT_EQ(tick(tree), S::SKIPPED);
  EXPECT_EQ(ticks("a") + ticks("b"), 0);
}

TEST_F(BtTest, SequenceWithMemoryResumesAtTheFailedChild) {
  auto tree = build(R"(<SequenceWithMemory><Probe name="a"/><Probe name="b" result="{r}"/></SequenceWithMemory>)");
  tree.rootBlackboard()->set<NodeStatus>("r", S::FAILURE);
  EXPECT_EQ(tick(tree), S::FAILURE);
  tree.rootBlackboard()->set<NodeStatus>("r", S::SUCCESS);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("a"), 1);  // not re-ticked after b failed
  EXPECT_EQ(ticks("b"), 2);
}

TEST_F(BtTest, ReactiveSequenceRechecksConditionsEveryTick) {
  auto tree =
      build(R"(<ReactiveSequence><Flag name="guard" value="true"/><Async name="act" ticks="3"/></ReactiveSequence>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("guard"), 4);
  EXPECT_EQ(probes["act"].starts, 1);
}

TEST_F(BtTest, ReactiveSequenceHaltsRunningActionWhenGuardFails) {
  auto tree =
      build(R"(<ReactiveSequence><Flag name="guard" value="{ok}"/><Async name="act" ticks="5"/></ReactiveSequence>)");
  tree.rootBlackboard()->set("ok", true);
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set("ok", false);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(halts("act"), 1);
  EXPECT_EQ(tree.findNode("Main/ReactiveSequence/act")->status(), S::IDLE);
}

TEST_F(BtTest, FallbackStopsAtFirstSuccess) {
  auto tree = build(R"(<Fallback><Probe name="a" result="FAILURE"/><Probe name="b"/><Probe name="c"/></Fallback>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("a"), 1);
  EXPECT_EQ(ticks("b"), 1);
  EXPECT_EQ(ticks("c"), 0);
}

TEST_F(BtTest, FallbackFailsWhenAllChildrenFail) {
  auto tree = build(R"(<Fallback><Probe name="a" result="FAILURE"/><AlwaysFailure/></Fallback>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
}

TEST_F(BtTest, FallbackResumesRunningChild) {
  auto tree = build(R"(<Fallback><Probe name="a" result="FAILURE"/><Async name="b" ticks="1"/></Fallback>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("a"), 1);
}

TEST_F(BtTest, ReactiveFallbackHaltsRunningChildWhenEarlierOneSucceeds) {
  auto tree =
      build(R"(<ReactiveFallback><Flag name="done" value="{done}"/><Async name="work" ticks="9"/></ReactiveFallback>)");
  tree.rootBlackboard()->set("done", false);
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set("done", true);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(halts("work"), 1);
}

TEST_F(BtTest, ParallelSucceedsAtSuccessThresholdAndHaltsTheRest) {
  auto tree = build(R"(<Parallel success_count="2" failure_count="2">
      <Probe name="a"/><Async name="b" ticks="1"/><Async name="c" ticks="9"/></Parallel>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(halts("c"), 1);
  EXPECT_EQ(ticks("a"), 1);  // a completed child is not ticked again
}

TEST_F(BtTest, ParallelFailsAtFailureThreshold) {
  auto tree = build(R"(<Parallel success_count="-1" failure_count="1">
      <Async name="a" ticks="5"/><Probe name="b" result="FAILURE"/></Parallel>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(halts("a"), 1);
}

TEST_F(BtTest, ParallelNegativeSuccessCountMeansAllChildren) {
  auto tree = build(R"(<Parallel success_count="-1"><Probe name="a"/><Async name="b" ticks="2"/></Parallel>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
}

TEST_F(BtTest, ParallelFailsWhenSuccessBecomesImpossible) {
  auto tree = build(R"(<Parallel success_count="2" failure_count="3">
      <Probe name="a" result="FAILURE"/><Probe name="b" result="FAILURE"/><Async name="c" ticks="9"/></Parallel>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
}

TEST_F(BtTest, ParallelThresholdAboveChildCountIsAnErrorWithThePath) {
  // from the blackboard: known only when ticked, a NodeError with the path (BT.CPP throws too)
  auto tree = build(R"(<Sequence><Script code="n := 3"/>
                       <Parallel success_count="{n}"><Probe name="a"/><Probe name="b"/></Parallel></Sequence>)");
  try {
    tick(tree);
    FAIL() << "expected NodeError";
  } catch (const NodeError& e) {
    EXPECT_EQ(e.path(), "Main/Sequence/Parallel");
    EXPECT_NE(std::string(e.what()).find("can never succeed"), std::string::npos);
  }
}

TEST_F(BtTest, ParallelLiteralThresholdsThatDoNotFitTheChildrenAreBuildErrors) {
  const std::string two = R"(><Probe name="a"/><Probe name="b"/></Parallel>)";
  for (const std::string attrs :
       {R"(success_count="3")", R"(failure_count="3")", R"(success_count="-4")", R"(failure_count="-100")"}) {
    try {
      build("<Parallel " + attrs + two);
      ADD_FAILURE() << attrs << " built";
    } catch (const BuildError& e) {
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_NE(e.message().find("Parallel 'Main/Parallel': " + attrs.substr(0, attrs.find('=') + 1)),
                std::string::npos)
          << e.what();
      EXPECT_NE(e.message().find("its 2 children"), std::string::npos) << e.what();
    }
  }
  // the limits themselves build: all of them, and -(N+1), which BT.CPP resolves to 0
  EXPECT_NO_THROW(build(R"(<Parallel success_count="2" failure_count="-3")" + two));
  const std::string two_all = R"(><Probe name="a"/><Probe name="b"/></ParallelAll>)";
  EXPECT_NO_THROW(build(R"(<ParallelAll max_failures="-3")" + two_all));
  EXPECT_THROW(build(R"(<ParallelAll max_failures="3")" + two_all), BuildError);
}

TEST_F(BtTest, ParallelAllWaitsForEveryChildAndCountsFailures) {
  auto tree = build(R"(<ParallelAll max_failures="2">
      <Probe name="a" result="FAILURE"/><Async name="b" ticks="2"/></ParallelAll>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);  // one failure < max_failures
  auto tree2 = build(R"(<ParallelAll max_failures="1">
      <Probe name="x" result="FAILURE"/><Probe name="y"/></ParallelAll>)");
  EXPECT_EQ(tick(tree2), S::FAILURE);
}

TEST_F(BtTest, IfThenElseTakesTheRightBranch) {
  auto tree = build(
      R"(<IfThenElse><Flag name="c" value="{c}"/><Probe name="then"/><Probe name="else" result="FAILURE"/></IfThenElse>)");
  tree.rootBlackboard()->set("c", true);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  tree.rootBlackboard()->set("c", false);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("then"), 1);
  EXPECT_EQ(ticks("else"), 1);
}

TEST_F(BtTest, IfThenElseWithoutElseFailsWhenConditionFails) {
  auto tree = build(R"(<IfThenElse><Flag value="false"/><Probe name="then"/></IfThenElse>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("then"), 0);
}

TEST_F(BtTest, IfThenElseDoesNotRecheckConditionWhileBranchRuns) {
  auto tree = build(R"(<IfThenElse><Flag name="c" value="true"/><Async name="then" ticks="2"/></IfThenElse>)");
  tick(tree);
  tick(tree);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("c"), 1);
}

TEST_F(BtTest, WhileDoElseHaltsTheRunningBranchWhenTheConditionChanges) {
  auto tree = build(
      R"(<WhileDoElse><Flag name="c" value="{c}"/><Async name="do" ticks="9"/><Async name="else" ticks="9"/></WhileDoElse>)");
  tree.rootBlackboard()->set("c", true);
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set("c", false);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(halts("do"), 1);
  EXPECT_EQ(probes["else"].starts, 1);
}

TEST_F(BtTest, SwitchSelectsCaseByStringNumberOrEnumAndFallsBackToDefault) {
  factory.registerScriptingEnum("RED", 1);
  factory.registerScriptingEnum("GREEN", 2);
  auto tree = build(R"(<Switch3 variable="{v}" case_1="RED" case_2="2" case_3="apple">
      <Probe name="one"/><Probe name="two"/><Probe name="three"/><Probe name="other"/></Switch3>)");
  auto bb = tree.rootBlackboard();
  bb->set<std::string>("v", "1");
  tick(tree);  // "1" == RED's value
  bb->set<std::string>("v", "GREEN");
  tick(tree);  // GREEN (2) == "2"
  bb->set<std::string>("v", "apple");
  tick(tree);
  bb->set<std::string>("v", "pear");
  tick(tree);
  EXPECT_EQ(ticks("one"), 1);
  EXPECT_EQ(ticks("two"), 1);
  EXPECT_EQ(ticks("three"), 1);
  EXPECT_EQ(ticks("other"), 1);
}

TEST_F(BtTest, SwitchMatchesTheNumberAScriptAssignedToItsVariable) {
  // BT.CPP runs this tree: the script's 3 is read by the string port `variable` as "3".
  auto tree = build(R"(<Sequence><Script code="n := 3"/>
      <Switch3 variable="{n}" case_1="3" case_2="3.5" case_3="4">
        <Probe name="three"/><Probe name="three_and_a_half"/><Probe name="four"/><Probe name="other"/>
      </Switch3></Sequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("three"), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("n"), "3");
  // a double is "3.500000", equal as a number to case_2
  auto real = build(R"(<Sequence><Script code="n := 3.5"/>
      <Switch3 variable="{n}" case_1="3" case_2="3.5" case_3="4">
        <Probe name="three"/><Probe name="three_and_a_half"/><Probe name="four"/><Probe name="other"/>
      </Switch3></Sequence>)");
  EXPECT_EQ(tick(real), S::SUCCESS);
  EXPECT_EQ(ticks("three_and_a_half"), 1);
  EXPECT_EQ(real.rootBlackboard()->get<std::string>("n"), "3.500000");
  EXPECT_EQ(ticks("three"), 1);
  EXPECT_EQ(ticks("other"), 0);
}

TEST_F(BtTest, SwitchHaltsRunningCaseWhenTheVariableChanges) {
  auto tree = build(R"(<Switch2 variable="{v}" case_1="a" case_2="b">
      <Async name="A" ticks="9"/><Async name="B" ticks="9"/><Probe name="D"/></Switch2>)");
  tree.rootBlackboard()->set<std::string>("v", "a");
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set<std::string>("v", "b");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(halts("A"), 1);
  EXPECT_EQ(probes["B"].starts, 1);
}

// ---- AsyncSequence / AsyncFallback ------------------------------------------------------------

TEST_F(BtTest, AsyncSequenceYieldsAfterEachChildThatSucceededInTheTickItStarted) {
  auto tree = build(R"(<AsyncSequence><Probe name="a"/><Probe name="b"/><Probe name="c"/></AsyncSequence>)");
  EXPECT_EQ(tree.tickExactlyOnce(), S::RUNNING);
  EXPECT_EQ(ticks("a"), 1);
  EXPECT_EQ(ticks("b"), 0);
  EXPECT_EQ(tree.tickExactlyOnce(), S::RUNNING);  // resumes at b, not at a
  EXPECT_EQ(ticks("a"), 1);
  EXPECT_EQ(ticks("b"), 1);
  EXPECT_EQ(tree.tickExactlyOnce(), S::SUCCESS);  // no yield after the last child
  EXPECT_EQ(ticks("c"), 1);
  for (const auto* n : tree.rootNode()->children()) EXPECT_EQ(n->status(), S::IDLE) << n->path();
}

TEST_F(BtTest, AsyncSequenceRunsToTheEndWithinOneTickOnceAsBtcppWakesTheTreeUp) {
  auto tree = build(R"(<AsyncSequence><Probe name="a"/><Probe name="b"/><Probe name="c"/></AsyncSequence>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("a") + ticks("b") + ticks("c"), 3);
  EXPECT_EQ(tree.tickCount(), 1u);
}

TEST_F(BtTest, AsyncSequenceLetsAReactiveGuardInterruptItBetweenChildren) {
  const std::string children = R"(<Probe name="a"/><Script code="ok = false"/><Probe name="b"/>)";
  auto plain = build("<ReactiveSequence><Flag name=\"guard\" value=\"{ok}\"/><Sequence>" + children +
                     "</Sequence></ReactiveSequence>");
  plain.rootBlackboard()->set("ok", true);
  EXPECT_EQ(tick(plain), S::SUCCESS);  // a Sequence runs b before the guard looks again
  EXPECT_EQ(ticks("b"), 1);
  probes.clear();
  auto async = build("<ReactiveSequence><Flag name=\"guard\" value=\"{ok}\"/><AsyncSequence>" + children +
                     "</AsyncSequence></ReactiveSequence>");
  async.rootBlackboard()->set("ok", true);
  EXPECT_EQ(tick(async), S::FAILURE);  // the guard, re-checked after the script, stops it
  EXPECT_EQ(ticks("guard"), 3);
  EXPECT_EQ(ticks("a"), 1);
  EXPECT_EQ(ticks("b"), 0);
}

TEST_F(BtTest, AsyncSequenceDoesNotYieldAfterAChildThatWasRunning) {
  auto tree = build(R"(<AsyncSequence><Async name="a" ticks="1"/><Probe name="b"/></AsyncSequence>)");
  EXPECT_EQ(tree.tickExactlyOnce(), S::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), S::SUCCESS);  // a finishes and b runs in the same tick
  EXPECT_EQ(ticks("b"), 1);
}

TEST_F(BtTest, AsyncSequenceFailsAndRestartsLikeSequence) {
  auto tree =
      build(R"(<AsyncSequence><Probe name="a"/><Probe name="b" result="FAILURE"/><Probe name="c"/></AsyncSequence>)");
  EXPECT_EQ(tree.tickExactlyOnce(), S::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), S::FAILURE);
  EXPECT_EQ(tree.tickExactlyOnce(), S::RUNNING);  // from a again
  EXPECT_EQ(ticks("a"), 2);
  EXPECT_EQ(ticks("c"), 0);
}

TEST_F(BtTest, AsyncFallbackYieldsAfterEachChildThatFailedInTheTickItStarted) {
  auto tree = build(R"(<AsyncFallback><Probe name="a" result="FAILURE"/><Probe name="b" result="FAILURE"/>
      <Probe name="c"/></AsyncFallback>)");
  EXPECT_EQ(tree.tickExactlyOnce(), S::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), S::RUNNING);
  EXPECT_EQ(tree.tickExactlyOnce(), S::SUCCESS);
  EXPECT_EQ(ticks("a"), 1);
  EXPECT_EQ(ticks("b"), 1);
  EXPECT_EQ(ticks("c"), 1);
  auto once =
      build(R"(<AsyncFallback><Probe name="x" result="FAILURE"/><Probe name="y" result="FAILURE"/></AsyncFallback>)");
  EXPECT_EQ(tick(once), S::FAILURE);  // woken up at once; FAILURE after the last child
  EXPECT_EQ(ticks("x") + ticks("y"), 2);
}

TEST_F(BtTest, WakeUpRequestsAreBoundedSoATreeThatAlwaysAsksCannotHangTheTick) {
  // Each re-tick flips n, so the Switch halts the AsyncSequence that just yielded and starts the
  // other, which yields at once again: BT.CPP would loop here forever.
  auto tree = build(R"(<Sequence><Script code="n := 0"/><ReactiveSequence><Script code="n := 1 - n"/>
      <Switch2 variable="{n}" case_1="1" case_2="7">
        <AsyncSequence><Probe name="a"/><Probe name="b"/></AsyncSequence>
        <AlwaysFailure/>
        <AsyncSequence><Probe name="c"/><Probe name="d"/></AsyncSequence>
      </Switch2></ReactiveSequence></Sequence>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(static_cast<std::size_t>(ticks("a") + ticks("c")), tree.nodes().size() + 1);
  EXPECT_EQ(ticks("b") + ticks("d"), 0);
}

// ---- TryCatch -----------------------------------------------------------------------------------

TEST_F(BtTest, TryCatchSucceedsWhenTheTryBlockSucceedsWithoutTheCatchChild) {
  auto tree = build(R"(<TryCatch><Probe name="a"/><Async name="b" ticks="1"/><Probe name="catch"/></TryCatch>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("a"), 1);  // resumed at b, as a Sequence
  EXPECT_EQ(ticks("catch"), 0);
}

TEST_F(BtTest, TryCatchRunsTheCatchChildInTheSameTickAndFailsWhateverItReturns) {
  auto tree = build(R"(<TryCatch><Probe name="a"/><Probe name="b" result="FAILURE"/><Probe name="c"/>
      <Probe name="catch"/></TryCatch>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("catch"), 1);
  EXPECT_EQ(ticks("c"), 0);
  EXPECT_EQ(tick(tree), S::FAILURE);  // the try block starts again from a
  EXPECT_EQ(ticks("a"), 2);
  for (const auto* n : tree.rootNode()->children()) EXPECT_EQ(n->status(), S::IDLE) << n->path();
}

TEST_F(BtTest, TryCatchKeepsTickingARunningCatchChildThenFails) {
  auto tree = build(R"(<TryCatch><Probe name="a" result="FAILURE"/><Async name="clean" ticks="2"/></TryCatch>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("a"), 1);  // the try block is not retried while the catch child runs
  EXPECT_EQ(probes["clean"].starts, 1);
}

TEST_F(BtTest, TryCatchRunsTheCatchChildWhenHaltedOnlyWithCatchOnHalt) {
  auto plain = build(R"(<TryCatch><Async name="work" ticks="9"/><Probe name="catch"/></TryCatch>)");
  EXPECT_EQ(tick(plain), S::RUNNING);
  plain.haltTree();
  EXPECT_EQ(halts("work"), 1);
  EXPECT_EQ(ticks("catch"), 0);

  auto cleanup = build(R"(<TryCatch catch_on_halt="true"><Async name="job" ticks="9"/>
      <Probe name="undo"/></TryCatch>)");
  EXPECT_EQ(tick(cleanup), S::RUNNING);
  cleanup.haltTree();
  EXPECT_EQ(halts("job"), 1);
  EXPECT_EQ(ticks("undo"), 1);
  for (const auto& n : cleanup.nodes()) EXPECT_EQ(n->status(), S::IDLE) << n->path();
}

TEST_F(BtTest, TryCatchHaltsACatchChildThatIsStillRunningWhenHalted) {
  // a guard turning false halts the TryCatch: one tick of clean-up, which is then halted too
  auto tree = build(R"(<ReactiveSequence><Flag value="{ok}"/><TryCatch catch_on_halt="true">
      <Async name="job" ticks="9"/><Async name="undo" ticks="5"/></TryCatch></ReactiveSequence>)");
  tree.rootBlackboard()->set("ok", true);
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set("ok", false);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(halts("job"), 1);
  EXPECT_EQ(probes["undo"].starts, 1);
  EXPECT_EQ(halts("undo"), 1);
  // halted while already catching: the catch child is halted, not run again
  probes.clear();
  auto catching = build(R"(<TryCatch catch_on_halt="true"><Probe name="a" result="FAILURE"/>
      <Async name="undo" ticks="5"/></TryCatch>)");
  EXPECT_EQ(tick(catching), S::RUNNING);
  catching.haltTree();
  EXPECT_EQ(probes["undo"].starts, 1);
  EXPECT_EQ(halts("undo"), 1);
}

TEST_F(BtTest, TryCatchOfSkippedTryChildrenIsSkippedAndNeedsTwoChildren) {
  auto tree = build(R"(<TryCatch><Probe name="a" _skipIf="true"/><Probe name="catch"/></TryCatch>)");
  EXPECT_EQ(tick(tree), S::SKIPPED);
  EXPECT_EQ(ticks("catch"), 0);
  EXPECT_THROW(build(R"(<TryCatch><Probe/></TryCatch>)"), BuildError);
}

TEST_F(BtTest, HaltTreeHaltsEveryRunningNode) {
  auto tree =
      build(R"(<Parallel success_count="-1"><Async name="a" ticks="9"/><Async name="b" ticks="9"/></Parallel>)");
  tick(tree);
  tree.haltTree();
  EXPECT_EQ(halts("a"), 1);
  EXPECT_EQ(halts("b"), 1);
  for (const auto& n : tree.nodes()) EXPECT_EQ(n->status(), S::IDLE);
}

}  // namespace
}  // namespace dronebee::bt::testing
