// The mission report's arithmetic, without a flight: MissionEventLog cutting a tree's transitions
// into attempts (SelectTarget's success to MarkTarget's, the first failing leaf as the reason),
// MissionTruthLog following the simulator's periods, and assembleReport() joining the onboard
// half with the truth: delivered and dropped from where the apples really ended up, not from what
// the tree believed; time per fruit over truly delivered attempts; the onboard-only report.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "bt_core/factory.hpp"
#include "runtime/mission_report.hpp"
#include "runtime/mission_truth.hpp"

namespace dronebee::runtime {
namespace {

using services::AppleStatus;

// ---- MissionEventLog on a small tree ----------------------------------------------------------

/// Stands in for any harvest leaf: RUNNING for `ticks` ticks after its start, then `result`;
/// `why` is its failure reason, as the real leaves give one.
class ScriptedLeaf final : public bt::StatefulActionNode {
 public:
  ScriptedLeaf(const std::string& name, bt::NodeConfig config) : StatefulActionNode(name, std::move(config)) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<int>("ticks", 0, "RUNNING ticks before the result"),
            bt::InputPort<bt::NodeStatus>("result", bt::NodeStatus::SUCCESS, "final status"),
            bt::InputPort<std::string>("why", std::string(), "failure reason")};
  }
  std::string failureReason() const override {
    return status() == bt::NodeStatus::FAILURE ? getInput<std::string>("why").value() : std::string();
  }

 protected:
  bt::NodeStatus onStart() override {
    remaining_ = getInput<int>("ticks").value();
    return remaining_ <= 0 ? getInput<bt::NodeStatus>("result").value() : bt::NodeStatus::RUNNING;
  }
  bt::NodeStatus onRunning() override {
    return --remaining_ <= 0 ? getInput<bt::NodeStatus>("result").value() : bt::NodeStatus::RUNNING;
  }
  void onHalted() override {}

 private:
  int remaining_ = 0;
};

/// SelectTarget's contract for the log: writes the chosen instance to `target` and succeeds.
class PickTarget final : public bt::SyncActionNode {
 public:
  PickTarget(const std::string& name, bt::NodeConfig config) : SyncActionNode(name, std::move(config)) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<int>("pick", "instance to choose"), bt::OutputPort<int>("target", "the chosen instance")};
  }

 protected:
  bt::NodeStatus tick() override {
    setOutput("target", getInput<int>("pick").value());
    return bt::NodeStatus::SUCCESS;
  }
};

/// MarkTarget's ports: the instance and what became of it.
class Mark final : public bt::SyncActionNode {
 public:
  Mark(const std::string& name, bt::NodeConfig config) : SyncActionNode(name, std::move(config)) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<int>("target", "instance"), bt::InputPort<std::string>("state", "delivered or failed")};
  }

 protected:
  bt::NodeStatus tick() override { return bt::NodeStatus::SUCCESS; }
};

// Clock: +20 ms before every tick, so tick k runs at k * 0.02 s.
//   tick 1-3  TakeOff (started at 0.02 s, done at 0.06 s); SelectTarget 4 at 0.06 s; Grasp starts
//   tick 4    Grasp done, MarkTarget delivered, SelectTarget 7 at 0.08 s; Servo starts
//   tick 5    Servo fails ("track lost"), the recovery's Release fails too, MarkTarget failed at
//             0.10 s; a leaf failing after the attempt is over; Land starts
//   tick 6-7  Land (done at 0.14 s)
constexpr const char* kTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <TakeOff ticks="2"/>
      <SelectTarget pick="4" target="{target}"/>
      <Grasp ticks="1"/>
      <MarkTarget target="{target}" state="delivered"/>
      <SelectTarget pick="7" target="{target}"/>
      <Fallback>
        <Sequence>
          <Servo ticks="1" result="FAILURE" why="track lost"/>
          <Grasp/>
        </Sequence>
        <Sequence>
          <ForceSuccess><Release result="FAILURE" why="a later failure"/></ForceSuccess>
          <MarkTarget target="{target}" state="failed"/>
        </Sequence>
      </Fallback>
      <ForceSuccess><Check result="FAILURE" why="outside any attempt"/></ForceSuccess>
      <MarkTarget target="{target}" state="delivered"/>
      <Land ticks="2"/>
    </Sequence>
  </BehaviorTree>
</root>)";

class EventLogTest : public ::testing::Test {
 protected:
  EventLogTest() {
    factory.setClock(clock);
    for (const char* id : {"TakeOff", "Grasp", "Servo", "Release", "Check", "Land"})
      factory.registerNodeType<ScriptedLeaf>(id);
    factory.registerNodeType<PickTarget>("SelectTarget");
    factory.registerNodeType<Mark>("MarkTarget");
    tree = factory.createTreeFromText(kTree);
    tree.addObserver(log);
  }
  bt::NodeStatus tick() {
    clock->advance(bt::fromMillis(20));
    return tree.tickOnce();
  }

  std::shared_ptr<bt::SimClock> clock = std::make_shared<bt::SimClock>();
  bt::BehaviorTreeFactory factory;
  bt::Tree tree;
  MissionEventLog log;
};

TEST_F(EventLogTest, AttemptsRunFromSelectTargetToMarkTargetWithTheFirstFailureAsTheReason) {
  for (int i = 0; i < 3; ++i) ASSERT_EQ(tick(), bt::NodeStatus::RUNNING);
  EXPECT_DOUBLE_EQ(log.takeOffStart(), 0.02);
  EXPECT_FALSE(log.graspJustFinished());
  ASSERT_EQ(log.attempts().size(), 1u);
  EXPECT_EQ(log.attempts()[0].target, 4);
  EXPECT_DOUBLE_EQ(log.attempts()[0].start_s, 0.06);

  ASSERT_EQ(tick(), bt::NodeStatus::RUNNING);
  EXPECT_TRUE(log.graspJustFinished());
  EXPECT_FALSE(log.graspJustFinished()) << "true once per finished Grasp";
  EXPECT_NE(log.activeLeaf().find("Servo"), std::string::npos) << log.activeLeaf();

  ASSERT_EQ(tick(), bt::NodeStatus::RUNNING);
  EXPECT_NE(log.activeLeaf().find("Land"), std::string::npos) << log.activeLeaf();
  EXPECT_LT(log.touchDown(), 0) << "not landed yet";
  ASSERT_EQ(tick(), bt::NodeStatus::RUNNING);
  ASSERT_EQ(tick(), bt::NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(log.touchDown(), 0.14);

  // The MarkTarget outside an attempt (no SelectTarget before it) opened none and changed none.
  const std::vector<OnboardAttempt>& a = log.attempts();
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].target, 4);
  EXPECT_DOUBLE_EQ(a[0].start_s, 0.06);
  EXPECT_DOUBLE_EQ(a[0].grasp_end_s, 0.08);
  EXPECT_DOUBLE_EQ(a[0].end_s, 0.08);
  EXPECT_TRUE(a[0].delivered);
  EXPECT_EQ(a[0].failure, "");
  EXPECT_EQ(a[1].target, 7);
  EXPECT_DOUBLE_EQ(a[1].start_s, 0.08);
  EXPECT_DOUBLE_EQ(a[1].grasp_end_s, -1) << "Grasp never ran in the second attempt";
  EXPECT_DOUBLE_EQ(a[1].end_s, 0.10);
  EXPECT_FALSE(a[1].delivered);
  EXPECT_EQ(a[1].failure, "Servo failed: track lost");
}

TEST(EventLog, SearchFlightRunsFromEachChosenViewpointToTheNextDetection) {
  // Detect, choose a viewpoint, fly 3 ticks, detect, choose, fly 2 ticks, detect; 20 ms a tick.
  constexpr const char* kSearch = R"(
<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
  <DetectFruit/><NextViewpoint/><Fly ticks="3"/>
  <DetectFruit/><NextViewpoint/><Fly ticks="2"/>
  <DetectFruit/>
</Sequence></BehaviorTree></root>)";
  auto clock = std::make_shared<bt::SimClock>();
  bt::BehaviorTreeFactory factory;
  factory.setClock(clock);
  for (const char* id : {"DetectFruit", "NextViewpoint", "Fly"}) factory.registerNodeType<ScriptedLeaf>(id);
  bt::Tree tree = factory.createTreeFromText(kSearch);
  MissionEventLog log;
  tree.addObserver(log);
  bt::NodeStatus s = bt::NodeStatus::RUNNING;
  for (int i = 0; i < 20 && s == bt::NodeStatus::RUNNING; ++i) {
    clock->advance(bt::fromMillis(20));
    s = tree.tickOnce();
  }
  ASSERT_EQ(s, bt::NodeStatus::SUCCESS);
  EXPECT_NEAR(log.searchFlight(), 0.06 + 0.04, 1e-9);
}

// ---- MissionTruthLog ----------------------------------------------------------------------------

PeriodTruth period(double t_s, std::vector<AppleStatus> statuses) {
  PeriodTruth p;
  p.stamp = bt::fromSeconds(t_s);
  for (std::size_t i = 0; i < statuses.size(); ++i)
    p.apples.push_back({statuses[i], Eigen::Vector3d(static_cast<double>(i), t_s, 0)});
  return p;
}

TEST(MissionTruthLog, KeepsTheStartTheEndTheFirstDeliveryAndWhatTheJawHeldAtEachGrasp) {
  MissionTruthLog log;
  EXPECT_TRUE(log.empty());
  log.observe(period(0.01, {AppleStatus::kOnStem, AppleStatus::kOnStem}));
  PeriodTruth gripping = period(2.0, {AppleStatus::kGripped, AppleStatus::kOnStem});
  gripping.grasp = "full";
  gripping.grasp_apple = 0;
  gripping.miss = "dx 0.01";
  log.observe(gripping);
  log.graspFinished(2.0);
  log.observe(period(5.0, {AppleStatus::kDelivered, AppleStatus::kOnStem}));
  PeriodTruth last = period(6.0, {AppleStatus::kDelivered, AppleStatus::kDropped});
  last.energy_wh = 1.5;
  last.battery_start = 1.0;
  last.battery_end = 0.9;
  log.observe(last);
  const TruthReport r = log.report();
  EXPECT_FALSE(log.empty());
  ASSERT_EQ(r.grasps.size(), 1u);
  EXPECT_EQ(r.grasps[0].kind, "full");
  EXPECT_EQ(r.grasps[0].apple, 0);
  EXPECT_EQ(r.grasps[0].miss, "dx 0.01");
  EXPECT_DOUBLE_EQ(r.grasps[0].t_s, 2.0);
  ASSERT_EQ(r.apples_start.size(), 2u);
  EXPECT_DOUBLE_EQ(r.apples_start[0].center.y(), 0.01) << "where the apples hung at the start";
  EXPECT_EQ(r.apples_end[1].status, AppleStatus::kDropped);
  EXPECT_EQ(r.delivered_at_s, (std::vector<double>{5.0, -1.0})) << "the first period delivered, not the last";
  EXPECT_DOUBLE_EQ(r.energy_wh, 1.5);
  EXPECT_DOUBLE_EQ(r.battery_end, 0.9);
}

// ---- assembleReport -----------------------------------------------------------------------------

OnboardAttempt attempt(int target, double start, double end, double grasp_end, bool tree_delivered,
                       std::string failure = "") {
  OnboardAttempt a;
  a.target = target;
  a.start_s = start;
  a.end_s = end;
  a.grasp_end_s = grasp_end;
  a.delivered = tree_delivered;
  a.failure = std::move(failure);
  return a;
}

AppleState apple(AppleStatus status, double x) {
  return AppleState{status, Eigen::Vector3d(x, 0, 1)};
}

// Six attempts over six apples (apple i hangs at x = i m):
//   0: apple 0 full, delivered at 15 s                   tree: delivered   truth: delivered
//   1: apple 1 partial, dropped on the way               tree: delivered   truth: not (dropped)
//   2: closed on nothing                                 tree: failed
//   3: apple 2 full, delivered at 41 s                   tree: delivered   truth: delivered
//   4: on the trellis                                    tree: failed
//   5: apple 4 full, still in the jaw when the mission ends (never marked)
OnboardReport onboard() {
  OnboardReport o;
  o.outcome = "SUCCESS";
  o.tree_status = "SUCCESS";
  o.sim_time_s = 60;
  o.flight_time_s = 50;
  o.energy_wh = 1.0;  // the onboard battery telemetry's figure
  o.battery_start = 0.95;
  o.battery_end = 0.85;
  o.ticks = 3000;
  o.notes = {"localization stale at 12.0 s"};
  o.attempts = {attempt(1, 10, 16, 12, true),
                attempt(2, 16, 31, 19, true),
                attempt(3, 31, 35, 33, false, "Grasp failed: jaw closed empty"),
                attempt(4, 35, 47, 38, true),
                attempt(5, 47, 52, 49, false, "Retreat failed: held fast"),
                attempt(6, 52, 0, 55, false)};
  // Map instances: two on apple 0 (one apple explains one instance), apple 3 at 9 cm (inside
  // the 10 cm gate), apple 5 at 11 cm (outside), and one nowhere near an apple.
  o.fruit_positions = {Eigen::Vector3d(0.05, 0, 1), Eigen::Vector3d(0.03, 0, 1), Eigen::Vector3d(3.09, 0, 1),
                       Eigen::Vector3d(5.11, 0, 1), Eigen::Vector3d(2.5, 2, 1)};
  return o;
}

TruthReport truth() {
  TruthReport t;
  t.grasps = {{12, "full", 0, "miss a"}, {19, "partial", 1, "miss b"}, {33, "none", -1, ""},
              {38, "full", 2, ""},       {49, "trellis", -1, ""},      {55, "full", 4, ""}};
  t.apples_start = {apple(AppleStatus::kOnStem, 0), apple(AppleStatus::kOnStem, 1), apple(AppleStatus::kOnStem, 2),
                    apple(AppleStatus::kOnStem, 3), apple(AppleStatus::kOnStem, 4), apple(AppleStatus::kOnStem, 5)};
  t.apples_end = {apple(AppleStatus::kDelivered, 9), apple(AppleStatus::kDropped, 8),
                  apple(AppleStatus::kDelivered, 9), apple(AppleStatus::kOnStem, 3),
                  apple(AppleStatus::kHarvested, 7), apple(AppleStatus::kOnStem, 5)};
  t.delivered_at_s = {15, -1, 41, -1, -1, -1};
  t.energy_wh = 2.5;
  t.battery_start = 1.0;
  t.battery_end = 0.8;
  return t;
}

TEST(AssembleReport, TheTruthDecidesDeliveredAndDroppedNotTheTreesBelief) {
  const TruthReport t = truth();
  const MissionReport r = assembleReport(onboard(), &t, 7.5);
  EXPECT_TRUE(r.has_truth);
  EXPECT_EQ(r.outcome, "SUCCESS");
  EXPECT_EQ(r.apples_in_world, 6);
  EXPECT_EQ(r.attempted, 6);
  EXPECT_EQ(r.tree_delivered, 3);
  EXPECT_EQ(r.delivered, 2);  // apples in the basket at the end
  EXPECT_EQ(r.dropped, 2);    // apple 1 on the floor, apple 4 still in the jaw
  EXPECT_EQ(r.grasped_full, 3);
  EXPECT_EQ(r.grasped_partial, 1);
  EXPECT_EQ(r.grasped_trellis, 1);
  ASSERT_EQ(r.attempts.size(), 6u);
  const bool delivered[] = {true, false, false, true, false, false};
  const bool believed[] = {true, true, false, true, false, false};
  const int apples[] = {0, 1, -1, 2, -1, 4};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(r.attempts[i].delivered, delivered[i]) << "attempt " << i;
    EXPECT_EQ(r.attempts[i].tree_delivered, believed[i]) << "attempt " << i;
    EXPECT_EQ(r.attempts[i].apple, apples[i]) << "attempt " << i;
    EXPECT_EQ(r.attempts[i].grasp, t.grasps[i].kind) << "attempt " << i;
  }
  EXPECT_EQ(r.attempts[0].miss, "miss a");
  EXPECT_EQ(r.attempts[2].failure, "Grasp failed: jaw closed empty");
  // Over the truly delivered attempts only: (16 - 10 + 47 - 35) / 2; the dropped one's 15 s not.
  EXPECT_DOUBLE_EQ(r.time_per_fruit_s, 9.0);
  EXPECT_DOUBLE_EQ(r.mission_time_per_fruit_s, 25.0);  // 50 s of flight / 2 delivered
  // Instances: the first on apple 0 and the one 9 cm from apple 3 are real; the second on apple
  // 0, the one 11 cm from apple 5 and the stray are not. Judged where the apples hung at the
  // start (apple 0 ended in the basket, far from its instance).
  EXPECT_EQ(r.fruit_detected, 5);
  EXPECT_EQ(r.fruit_detected_real, 2);
  // Energy and charge from the truth; times, ticks and notes from the onboard half.
  EXPECT_DOUBLE_EQ(r.energy_wh, 2.5);
  EXPECT_DOUBLE_EQ(r.battery_start, 1.0);
  EXPECT_DOUBLE_EQ(r.battery_end, 0.8);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 60);
  EXPECT_DOUBLE_EQ(r.wall_time_s, 7.5);
  EXPECT_DOUBLE_EQ(r.flight_time_s, 50);
  EXPECT_EQ(r.ticks, 3000u);
  EXPECT_EQ(r.notes, onboard().notes);
}

TEST(AssembleReport, ADeliveryBelongsToTheAttemptThatGraspedTheAppleLast) {
  // Attempt 0 grasps apple 0 and loses it on the rig; attempt 1 grasps it again and delivers it
  // at 25 s: the delivery is attempt 1's. A delivery before an attempt began is not its own.
  OnboardReport o;
  o.sim_time_s = 30;
  o.attempts = {attempt(1, 10, 18, 12, false, "Retreat failed"), attempt(1, 18, 26, 20, true)};
  TruthReport t;
  t.grasps = {{12, "full", 0, ""}, {20, "full", 0, ""}};
  t.apples_start = {apple(AppleStatus::kOnStem, 0)};
  t.apples_end = {apple(AppleStatus::kDelivered, 9)};
  t.delivered_at_s = {25};
  MissionReport r = assembleReport(o, &t, 0);
  ASSERT_EQ(r.attempts.size(), 2u);
  EXPECT_FALSE(r.attempts[0].delivered);
  EXPECT_TRUE(r.attempts[1].delivered);
  EXPECT_DOUBLE_EQ(r.time_per_fruit_s, 8.0);
  t.delivered_at_s = {9};  // already in the basket before either attempt began
  r = assembleReport(o, &t, 0);
  EXPECT_FALSE(r.attempts[0].delivered);
  EXPECT_FALSE(r.attempts[1].delivered);
  EXPECT_DOUBLE_EQ(r.time_per_fruit_s, 0.0);
  EXPECT_EQ(r.delivered, 1) << "the basket's count stays the truth's";
}

TEST(AssembleReport, ACrashInTheTruthIsTheOutcome) {
  TruthReport t = truth();
  t.crash = "crash: hit the floor at 3.2 m/s";
  const MissionReport r = assembleReport(onboard(), &t, 0);
  EXPECT_EQ(r.outcome, "crash: hit the floor at 3.2 m/s");
  EXPECT_EQ(r.tree_status, "SUCCESS");
}

TEST(AssembleReport, WithoutTruthTheReportIsTheOnboardView) {
  const MissionReport r = assembleReport(onboard(), nullptr, 0);
  EXPECT_FALSE(r.has_truth);
  EXPECT_EQ(r.outcome, "SUCCESS");
  EXPECT_EQ(r.apples_in_world, 0);
  EXPECT_EQ(r.attempted, 6);
  EXPECT_EQ(r.tree_delivered, 3);
  EXPECT_EQ(r.delivered, 3);  // what the tree believed: nothing to check it against
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.grasped_full + r.grasped_partial + r.grasped_trellis, 0);
  for (const AttemptRecord& a : r.attempts) {
    EXPECT_EQ(a.delivered, a.tree_delivered);
    EXPECT_EQ(a.apple, -1);
    EXPECT_EQ(a.grasp, "");
  }
  EXPECT_DOUBLE_EQ(r.time_per_fruit_s, (6.0 + 15.0 + 12.0) / 3.0);
  EXPECT_DOUBLE_EQ(r.mission_time_per_fruit_s, 50.0 / 3.0);  // flight time / delivered
  EXPECT_EQ(r.fruit_detected, 5);
  EXPECT_EQ(r.fruit_detected_real, 5);
  EXPECT_DOUBLE_EQ(r.energy_wh, 1.0);
  EXPECT_DOUBLE_EQ(r.battery_start, 0.95);
  EXPECT_DOUBLE_EQ(r.battery_end, 0.85);
}

TEST(AssembleReport, TheRigSaysWhatIsLeftOnItSeenAndNeverSeen) {
  // Apples 3 and 5 are still on the rig: the map found apple 3 (9 cm), never apple 5 (11 cm).
  TruthReport t = truth();
  MissionReport r = assembleReport(onboard(), &t, 0);
  EXPECT_EQ(r.apples_left_seen, 1);
  EXPECT_EQ(r.apples_left_unseen, 1);
  EXPECT_EQ(r.rig, "apples left unseen");
  EXPECT_NE(r.toJson().find("\"rig\":\"apples left unseen\",\"apples_left_seen\":1,\"apples_left_unseen\":1"),
            std::string::npos);
  t.apples_end[5].status = AppleStatus::kDelivered;
  r = assembleReport(onboard(), &t, 0);
  EXPECT_EQ(r.apples_left_unseen, 0);
  EXPECT_EQ(r.rig, "apples left");
  t.apples_end[3].status = AppleStatus::kDropped;
  EXPECT_EQ(assembleReport(onboard(), &t, 0).rig, "cleared");
}

TEST(AssembleReport, NothingFoundIsNotAClearedRig) {
  OnboardReport o = onboard();
  o.fruit_positions.clear();
  o.attempts.clear();
  TruthReport t = truth();
  t.grasps.clear();
  t.apples_end = t.apples_start;
  const MissionReport r = assembleReport(o, &t, 0);
  EXPECT_EQ(r.rig, "nothing found");
  EXPECT_EQ(r.apples_left_unseen, 6);
  EXPECT_EQ(r.apples_left_seen, 0);
}

TEST(AssembleReport, ASearchThatDidNotEndIsNotSearchedWhateverTheTreeSays) {
  OnboardReport o = onboard();
  const TruthReport t = truth();
  EXPECT_FALSE(assembleReport(o, &t, 0).searchUnfinished()) << "no search asked for: one hover point";
  o.search.started = true;
  o.search.coverage = 0.4;
  MissionReport r = assembleReport(o, &t, 0);
  EXPECT_TRUE(r.searchUnfinished());
  EXPECT_EQ(r.rig, "not searched");
  o.search.ended = "covered";
  r = assembleReport(o, &t, 0);
  EXPECT_FALSE(r.searchUnfinished());
  EXPECT_EQ(r.rig, "apples left unseen");
}

TEST(AssembleReport, WithoutTruthTheRigIsWhatTheMapStillHolds) {
  OnboardReport o = onboard();
  o.fruit_left = 2;
  MissionReport r = assembleReport(o, nullptr, 0);
  EXPECT_EQ(r.rig, "apples left");
  EXPECT_EQ(r.apples_left_unseen, -1) << "unknown without truth";
  o.fruit_left = 0;
  EXPECT_EQ(assembleReport(o, nullptr, 0).rig, "cleared");
}

TEST(AssembleReport, NothingDeliveredGivesZeroTimesNotADivisionByZero) {
  OnboardReport o;
  o.sim_time_s = 40;
  o.attempts = {attempt(1, 10, 18, 12, false, "Grasp failed")};
  TruthReport t;
  t.grasps = {{12, "none", -1, ""}};
  t.apples_start = t.apples_end = {apple(AppleStatus::kOnStem, 0)};
  t.delivered_at_s = {-1};
  const MissionReport r = assembleReport(o, &t, 0);
  EXPECT_EQ(r.delivered, 0);
  EXPECT_EQ(r.time_per_fruit_s, 0.0);
  EXPECT_EQ(r.mission_time_per_fruit_s, 0.0);
}

}  // namespace
}  // namespace dronebee::runtime
