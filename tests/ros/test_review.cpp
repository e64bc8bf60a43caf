// `dronebee review` logic on recorded missions with known failures: timeline, per-node counts,
// failures with the service call that caused them, --at snapshots, and the HTML page rendered by
// headless Chromium.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "ros/mission_log.hpp"
#include "ros/mission_recorder.hpp"
#include "ros/review.hpp"
#include "tests/ros/ros_test_util.hpp"

namespace dronebee::ros {
namespace {

using bt::NodeStatus;

// The gripper service a real IsGrasped would call, answering "not grasped" when the mock fails.
class GripperServiceStandIn final : public bt::TreeObserver {
 public:
  explicit GripperServiceStandIn(services::ServiceCallLogger& logger) : logger_(logger) {}
  void onStatusChange(const bt::StatusChange& c) override {
    if (c.node.registrationId() == "IsGrasped" && bt::isCompleted(c.current)) {
      const bool ok = c.current == NodeStatus::SUCCESS;
      logger_.logServiceCall({"gripper/state", c.node.path(), "query",
                              ok ? "closed on fruit" : "closed on trellis wood: no fruit", ok, c.stamp, 0});
    }
  }

 private:
  services::ServiceCallLogger& logger_;
};

MissionLog record(const std::string& mocks, const std::string& bag_name) {
  const std::string bag = test::scratchPath(bag_name);
  {
    test::MockedMission m(mocks);
    auto rec = makeBagRecorder(m.tree, bag);
    GripperServiceStandIn gripper(*rec);
    m.tree.addObserver(gripper);
    m.fly([&] { rec->logSample("battery_percent", m.clock->now(), 100.0 - 0.01 * m.tree.tickCount()); });
    m.tree.removeObserver(gripper);
  }
  return readMissionBag(bag);
}

std::vector<std::string> timelineIds(const MissionLog& log, const MissionReview& r) {
  std::vector<std::string> ids;
  for (const NodeRun& run : r.timeline) {
    const TreeNodeInfo& n = log.tree.nodes[static_cast<std::size_t>(run.node)];
    if (n.kind == "SubTree") continue;
    const std::string result = run.result == NodeStatus::IDLE ? "HALTED" : std::string(bt::toString(run.result));
    ids.push_back(n.id + (run.result == NodeStatus::SUCCESS ? "" : ":" + result));
  }
  return ids;
}

const TreeNodeInfo& node(const MissionLog& log, int i) {
  return log.tree.nodes[static_cast<std::size_t>(i)];
}

TEST(Review, GraspFailureTimelineAndCause) {
  const MissionLog log = record("grasp_fails.json", "review_grasp.bag");
  const MissionReview r = reviewMission(log);
  std::ostringstream text;
  printReview(log, r, text);
  std::cout << text.str();
  EXPECT_EQ(r.result, NodeStatus::SUCCESS);

  const std::vector<std::string> ids = timelineIds(log, r);
  // PickFruit tries twice (the second time short of the wood) before it marks the target.
  const std::vector<std::string> first_fruit{
      "DetectFruit", "SelectTarget",      "OpenGripper", "PreshapeJaw", "VisualServo",
      "Grasp",       "IsGrasped:FAILURE", "Release",     "PreshapeJaw", "VisualServo",
      "Grasp",       "IsGrasped:FAILURE", "Release",     "MarkTarget",  "ReturnToHover"};
  const std::vector<std::string> start{"ArmMotors", "TakeOff", "Hover"};
  ASSERT_GE(ids.size(), 3 + first_fruit.size());
  EXPECT_EQ(std::vector<std::string>(ids.begin(), ids.begin() + 3), start);
  EXPECT_EQ(std::vector<std::string>(ids.begin() + 3, ids.begin() + 3 + static_cast<long>(first_fruit.size())),
            first_fruit);
  // The mock's search ends after the first view (NextViewpoint fails: "search ended").
  EXPECT_EQ(
      std::vector<std::string>(ids.end() - 5, ids.end()),
      (std::vector<std::string>{"DetectFruit", "SelectTarget:FAILURE", "NextViewpoint:FAILURE", "Land", "Disarm"}));

  // Both tries on the first apple, then "no target left", then the end of the search.
  ASSERT_EQ(r.failures.size(), 4u);
  for (int k = 0; k < 2; ++k) {
    const FailureReport& grasp = r.failures[static_cast<std::size_t>(k)];
    EXPECT_EQ(node(log, grasp.node).id, "IsGrasped") << k;
    ASSERT_TRUE(grasp.cause.has_value()) << k;
    EXPECT_EQ(grasp.cause->service, "gripper/state");
    EXPECT_FALSE(grasp.cause->ok);
    ASSERT_FALSE(grasp.propagated.empty());
    EXPECT_EQ(node(log, grasp.propagated.front()).name, "grasp_and_deliver");
  }
  EXPECT_NE(r.failures[0].node, r.failures[1].node);  // the two tries are two subtree instances
  EXPECT_EQ(node(log, r.failures[2].node).id, "SelectTarget");
  EXPECT_FALSE(r.failures[2].cause.has_value());

  // Per-node counts and RUNNING time (mocks: VisualServo runs 3 s per try: 2 tries on the first
  // apple, one on each of the other two). Each try is its own node instance in the tree.
  int servo_runs = 0, servo_successes = 0;
  bt::Nanoseconds servo_running = 0;
  for (std::size_t i = 0; i < log.tree.nodes.size(); ++i) {
    if (log.tree.nodes[i].id != "VisualServo") continue;
    servo_runs += r.stats[i].runs;
    servo_successes += r.stats[i].successes;
    servo_running += r.stats[i].running;
  }
  EXPECT_EQ(servo_runs, 4);
  EXPECT_EQ(servo_successes, 4);
  EXPECT_EQ(servo_running, 4 * 3 * bt::kNanosPerSecond);
  EXPECT_NE(text.str().find("caused by gripper/state(query) -> closed on trellis wood"), std::string::npos);
}

TEST(Review, KillSwitchHaltsTheRetreatAndLandsSafely) {
  const MissionLog log = record("kill_switch.json", "review_kill.bag");
  const MissionReview r = reviewMission(log);
  EXPECT_EQ(r.result, NodeStatus::FAILURE);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_EQ(node(log, r.failures.front().node).id, "KillSwitchReleased");
  const std::vector<std::string> ids = timelineIds(log, r);
  // kill_switch.json presses it at 12 s: during the first Retreat (10.4 s servo + grasp end at 11.2 s).
  const auto halted = std::find(ids.begin(), ids.end(), "Retreat:HALTED");
  ASSERT_NE(halted, ids.end());
  EXPECT_EQ(std::vector<std::string>(halted + 1, ids.end()),
            (std::vector<std::string>{"KillSwitchReleased:FAILURE", "Land", "Disarm"}));
  bool safe_landing = false;
  for (const NodeRun& run : r.timeline)
    safe_landing |= node(log, run.node).name == "SafeLanding" || node(log, run.node).id == "SafeLanding";
  for (const NodeRun& run : r.timeline)
    for (const auto& [k, v] : node(log, run.node).ports) safe_landing |= k == "ID" && v == "SafeLanding";
  EXPECT_TRUE(safe_landing);
}

TEST(Review, AtShowsTreeAndBlackboardOfThatMoment) {
  const MissionLog log = record("grasp_fails.json", "review_at.bag");
  const MissionReview r = reviewMission(log);
  const FailureReport& f = r.failures.front();
  const Snapshot s = snapshotAt(log, f.stamp);
  EXPECT_EQ(s.tick, f.tick);
  EXPECT_EQ(s.status[static_cast<std::size_t>(f.node)], NodeStatus::FAILURE);  // failed in this tick
  const int root = 0;
  EXPECT_EQ(s.status[root], NodeStatus::RUNNING);
  std::map<std::string, std::string> bb;
  for (const auto& w : s.blackboard) bb[w.key] = w.value;
  EXPECT_EQ(bb["harvested"], "0");
  EXPECT_EQ(bb["airborne"], "true");
  // One tick later the failed node is IDLE again and the recovery has run.
  const Snapshot later = snapshotAt(log, f.stamp + test::kTickPeriod);
  EXPECT_EQ(later.status[static_cast<std::size_t>(f.node)], NodeStatus::IDLE);
  const Snapshot end = snapshotAt(log, log.end);
  for (const auto& w : end.blackboard) {
    if (w.key == "failed_attempts") {
      EXPECT_EQ(w.value, "1");
    }
  }
}

TEST(Review, HtmlPageRendersInHeadlessChromium) {
  const std::string chromium = "/usr/bin/chromium";
  if (!std::filesystem::exists(chromium))
    GTEST_SKIP() << "Debian package chromium not installed (scripts/install_deps.sh)";
  const MissionLog log = record("grasp_fails.json", "review_html.bag");
  const MissionReview r = reviewMission(log);
  const std::string page = test::scratchPath("grasp_fails.html");
  std::ofstream(page) << reviewHtml(log, r, "grasp_fails.bag");
  const FailureReport& f = r.failures.front();
  char at[32];
  std::snprintf(at, sizeof at, "%.3f", bt::toSeconds(f.stamp));
  const std::string profile = test::scratchPath("chromium_profile");
  const std::string cmd = "HOME=" + profile + " timeout 120 " + chromium +
                          " --headless --no-sandbox --disable-gpu --disable-background-networking"
                          " --disable-component-update --disable-sync --no-first-run --user-data-dir=" +
                          profile + " --dump-dom 'file://" + page + "#t=" + at + "' 2>/dev/null";
  int rc = -1;
  const std::string dom = test::capture(cmd, &rc);
  ASSERT_EQ(rc, 0) << dom.substr(0, 500);
  // The slider's moment, the failed node coloured as failed, the running mission, the plots.
  EXPECT_NE(dom.find("<span id=\"now\">" + std::string(at) + "</span>"), std::string::npos);
  const std::string failed = "data-path=\"" + node(log, f.node).path + "\"";
  const std::size_t pos = dom.find(failed);
  ASSERT_NE(pos, std::string::npos);
  const std::size_t tag = dom.rfind("<rect", pos);
  EXPECT_NE(dom.substr(tag, pos - tag).find("st-FAILURE"), std::string::npos) << dom.substr(tag, pos - tag + 100);
  EXPECT_NE(dom.find("class=\"node st-RUNNING\""), std::string::npos);
  std::size_t polylines = 0;
  for (std::size_t p = 0; (p = dom.find("<polyline", p)) != std::string::npos; ++p) ++polylines;
  EXPECT_EQ(polylines, log.series.size());
  EXPECT_NE(dom.find("data-name=\"battery_percent\""), std::string::npos);
  EXPECT_NE(dom.find("<td>failed_attempts</td>"), std::string::npos);
}

}  // namespace
}  // namespace dronebee::ros
