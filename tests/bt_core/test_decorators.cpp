// Conformance: decorators, including the clock-driven ones (no timer threads, no sleeps).
#include "bt_core/decorators/loop_node.hpp"
#include "tests/bt_core/bt_fixture.hpp"

namespace dronebee::bt::testing {
namespace {

using S = NodeStatus;

TEST_F(BtTest, InverterSwapsResultsAndPassesRunning) {
  auto t1 = build(R"(<Inverter><Probe result="FAILURE"/></Inverter>)");
  EXPECT_EQ(tick(t1), S::SUCCESS);
  auto t2 = build(R"(<Inverter><AlwaysSuccess/></Inverter>)");
  EXPECT_EQ(tick(t2), S::FAILURE);
  auto t3 = build(R"(<Inverter><Async ticks="1"/></Inverter>)");
  EXPECT_EQ(tick(t3), S::RUNNING);
  EXPECT_EQ(tick(t3), S::FAILURE);
}

TEST_F(BtTest, ForceSuccessAndForceFailureOverrideCompletedResults) {
  auto t1 = build(R"(<ForceSuccess><AlwaysFailure/></ForceSuccess>)");
  EXPECT_EQ(tick(t1), S::SUCCESS);
  auto t2 = build(R"(<ForceFailure><AlwaysSuccess/></ForceFailure>)");
  EXPECT_EQ(tick(t2), S::FAILURE);
  auto t3 = build(R"(<ForceFailure><Async ticks="1"/></ForceFailure>)");
  EXPECT_EQ(tick(t3), S::RUNNING);
}

TEST_F(BtTest, RepeatRunsASynchronousChildNTimesInOneTick) {
  auto tree = build(R"(<Repeat num_cycles="3"><Probe name="p"/></Repeat>)");
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("p"), 3);
}

TEST_F(BtTest, RepeatStopsAtTheFirstFailure) {
  auto tree = build(R"(<Repeat num_cycles="5"><Probe name="p" result="FAILURE"/></Repeat>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("p"), 1);
}

TEST_F(BtTest, RepeatOfAnAsynchronousChildSpansTicks) {
  auto tree = build(R"(<Repeat num_cycles="2"><Async name="a" ticks="1"/></Repeat>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);  // first cycle done, second started
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(probes["a"].starts, 2);
}

TEST_F(BtTest, RepeatForeverRunsOneCyclePerTickInsteadOfHanging) {
  auto tree = build(R"(<Repeat num_cycles="-1"><Probe name="p"/></Repeat>)");
  for (int i = 0; i < 4; ++i) EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(ticks("p"), 4);
}

TEST_F(BtTest, RetryUntilSuccessfulGivesUpAfterNumAttempts) {
  auto tree =
      build(R"(<RetryUntilSuccessful num_attempts="3"><Probe name="p" result="FAILURE"/></RetryUntilSuccessful>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("p"), 3);
}

TEST_F(BtTest, RetryUntilSuccessfulStopsAtSuccess) {
  // A script turns the second attempt into a success.
  auto t2 = build(R"(<Sequence><Script code="n := 0"/>
      <RetryUntilSuccessful num_attempts="5"><Sequence><Script code="n += 1"/><ScriptCondition code="n >= 2"/></Sequence></RetryUntilSuccessful>
      </Sequence>)");
  EXPECT_EQ(tick(t2), S::SUCCESS);
  EXPECT_EQ(t2.rootBlackboard()->get<int>("n"), 2);
}

TEST_F(BtTest, KeepRunningUntilFailureRestartsSucceedingChild) {
  auto tree = build(R"(<KeepRunningUntilFailure><Flag name="f" value="{ok}"/></KeepRunningUntilFailure>)");
  tree.rootBlackboard()->set("ok", true);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set("ok", false);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("f"), 3);
}

TEST_F(BtTest, TimeoutHaltsTheChildWhenTheClockPassesTheLimit) {
  auto tree = build(R"(<Timeout msec="100"><Async name="slow" ticks="100"/></Timeout>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree, 60), S::RUNNING);
  EXPECT_EQ(tick(tree, 40), S::FAILURE);  // exactly 100 ms after the start
  EXPECT_EQ(halts("slow"), 1);
}

TEST_F(BtTest, TimeoutPassesThroughAResultInTime) {
  auto tree = build(R"(<Timeout msec="100"><Async name="quick" ticks="2" result="FAILURE"/></Timeout>)");
  tick(tree);
  tick(tree, 10);
  EXPECT_EQ(tick(tree, 10), S::FAILURE);
  EXPECT_EQ(halts("quick"), 0);
  // Re-armed: the next activation gets the full 100 ms again.
  EXPECT_EQ(tick(tree, 500), S::RUNNING);
}

TEST_F(BtTest, DelayWaitsOnTheClockBeforeTickingTheChild) {
  auto tree = build(R"(<Delay delay_msec="50"><Probe name="p"/></Delay>)");
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree, 49), S::RUNNING);
  EXPECT_EQ(ticks("p"), 0);
  EXPECT_EQ(tick(tree, 1), S::SUCCESS);
  EXPECT_EQ(ticks("p"), 1);
}

TEST_F(BtTest, RunOnceSkipsAfterTheFirstCompletion) {
  auto tree = build(R"(<Sequence><RunOnce><Probe name="once"/></RunOnce><Probe name="always"/></Sequence>)");
  tick(tree);
  tick(tree);
  EXPECT_EQ(ticks("once"), 1);
  EXPECT_EQ(ticks("always"), 2);
}

TEST_F(BtTest, RunOnceCanRepeatTheFirstResult) {
  auto tree = build(R"(<RunOnce then_skip="false"><Probe name="p" result="FAILURE"/></RunOnce>)");
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_EQ(ticks("p"), 1);
}

TEST_F(BtTest, PreconditionGatesTheChildAndReturnsElse) {
  auto tree = build(R"(<Precondition if="battery > 30" else="SKIPPED"><Probe name="p"/></Precondition>)");
  tree.rootBlackboard()->set("battery", 20.0);
  EXPECT_EQ(tick(tree), S::SKIPPED);
  tree.rootBlackboard()->set("battery", 80.0);
  EXPECT_EQ(tick(tree), S::SUCCESS);
  EXPECT_EQ(ticks("p"), 1);
}

TEST_F(BtTest, PreconditionIsNotRecheckedWhileTheChildRuns) {
  auto tree = build(R"(<Precondition if="go"><Async name="a" ticks="2"/></Precondition>)");
  tree.rootBlackboard()->set("go", true);
  EXPECT_EQ(tick(tree), S::RUNNING);
  tree.rootBlackboard()->set("go", false);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::SUCCESS);
}

TEST_F(BtTest, LoopIntPopsOneValuePerIterationFromALiteralQueue) {
  auto tree = build(R"(<Sequence><Script code="sum := 0"/>
      <LoopInt queue="1;2;3" value="{x}"><Script code="sum += x"/></LoopInt></Sequence>)");
  NodeStatus s = S::RUNNING;
  int n = 0;
  while (s == S::RUNNING && n++ < 10) s = tick(tree);
  EXPECT_EQ(s, S::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("sum"), 6);
  EXPECT_EQ(n, 4);  // three iterations, then the empty queue returns if_empty
}

TEST_F(BtTest, LoopStringConsumesASharedQueueFromTheBlackboard) {
  auto tree = build(
      R"(<LoopString queue="{names}" value="{name}" if_empty="FAILURE"><Script code="last := name"/></LoopString>)");
  auto q = std::make_shared<std::deque<std::string>>(std::deque<std::string>{"apple", "pear"});
  tree.rootBlackboard()->set<SharedQueue<std::string>>("names", q);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::RUNNING);
  EXPECT_EQ(tick(tree), S::FAILURE);
  EXPECT_TRUE(q->empty());
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("last"), "pear");
}

}  // namespace
}  // namespace dronebee::bt::testing
