// The mission recorder: bag round trip (C++ API and the rosbag / rostopic command-line tools),
// logging under pressure, missing master, unwritable disk, service-call logging, and recovery of
// a bag whose writer was killed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <mutex>
#include <sstream>

#include "ros/mission_log.hpp"
#include "ros/mission_recorder.hpp"
#include "tests/ros/ros_test_util.hpp"

namespace dronebee::ros {
namespace {

using bt::NodeStatus;
using test::MockedMission;

void expectSameTrace(const std::vector<bt::RecordedTransition>& expected, const std::vector<LoggedTransition>& got) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE("transition " + std::to_string(i));
    EXPECT_EQ(got[i].stamp, expected[i].stamp);
    EXPECT_EQ(got[i].tick, expected[i].tick);
    EXPECT_EQ(got[i].uid, expected[i].uid);
    EXPECT_EQ(got[i].path, expected[i].path);
    EXPECT_EQ(got[i].id, expected[i].registration_id);
    EXPECT_EQ(got[i].previous, expected[i].previous);
    EXPECT_EQ(got[i].current, expected[i].current);
  }
}

struct RecordedNominal {
  std::string bag;
  std::vector<bt::RecordedTransition> trace;
  std::uint64_t ticks = 0;
  bt::Nanoseconds end = 0;
};

RecordedNominal recordNominal(const std::string& bag_name) {
  {
    RecordedNominal out;
    out.bag = test::scratchPath(bag_name);
    MockedMission m("nominal.json");
    auto rec = makeBagRecorder(m.tree, out.bag);
    EXPECT_EQ(m.fly([&] { rec->logSample("battery_voltage", m.clock->now(), 25.2 - 1e-3 * m.tree.tickCount()); }),
              NodeStatus::SUCCESS);
    rec->close();
    EXPECT_EQ(rec->stats().error, "");
    EXPECT_EQ(rec->stats().dropped, 0u);
    out.trace = m.trace.transitions();
    out.ticks = m.tree.tickCount();
    out.end = m.clock->now();
    return out;
  }
}

TEST(MissionRecorder, BagRoundTripHasEveryTransitionInOrder) {
  const RecordedNominal r = recordNominal("round_trip.bag");
  const MissionLog log = readMissionBag(r.bag);
  expectSameTrace(r.trace, log.transitions);
  EXPECT_EQ(log.tree.main_tree_id, "Harvest");
  EXPECT_EQ(log.tree_hash.size(), 16u);
  ASSERT_FALSE(log.tree.nodes.empty());
  EXPECT_EQ(log.tree.nodes.front().path, r.trace.front().path.substr(0, log.tree.nodes.front().path.size()));
  ASSERT_EQ(log.ticks.size(), r.ticks);
  EXPECT_EQ(log.ticks.back().root, NodeStatus::SUCCESS);
  for (std::size_t i = 1; i < log.ticks.size(); ++i)
    EXPECT_EQ(log.ticks[i].stamp - log.ticks[i - 1].stamp, test::kTickPeriod);
  EXPECT_EQ(log.end, r.end);
  ASSERT_TRUE(log.logger.has_value());
  EXPECT_EQ(log.logger->dropped, 0u);
  // The blackboard ends as the mission left it.
  std::map<std::string, std::string> last;
  for (const auto& w : log.blackboard) last[w.key] = w.value;
  EXPECT_EQ(last["harvested"], "3");
  EXPECT_EQ(last["aborted"], "false");
  // Numeric series: the logged battery and the numeric blackboard keys.
  bool battery = false, harvested = false;
  for (const Series& s : log.series) {
    battery |= s.name == "battery_voltage" && s.points.size() == r.ticks;
    harvested |= s.name == "blackboard/harvested";
  }
  EXPECT_TRUE(battery);
  EXPECT_TRUE(harvested);
}

TEST(MissionRecorder, RosbagInfoAndRostopicEchoReadTheBag) {
  test::prepareRosToolEnvironment();
  const RecordedNominal r = recordNominal("cli_tools.bag");
  int rc = -1;
  const std::string info = test::capture("rosbag info " + r.bag + " 2>&1", &rc);
  ASSERT_EQ(rc, 0) << info;
  EXPECT_NE(info.find("dronebee_msgs/StatusChange"), std::string::npos) << info;
  EXPECT_NE(info.find("dronebee_msgs/BehaviorTree"), std::string::npos) << info;
  EXPECT_NE(info.find("/dronebee/status_change"), std::string::npos) << info;
  EXPECT_NE(info.find(std::to_string(r.trace.size()) + " msgs"), std::string::npos) << info;

  const std::string echo = test::capture("rostopic echo -b " + r.bag + " /dronebee/status_change 2>&1", &rc);
  ASSERT_EQ(rc, 0) << echo.substr(0, 2000);
  std::vector<std::string> paths, currents;
  std::istringstream in(echo);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("path: ", 0) == 0) {
      std::string p = line.substr(6);
      if (p.size() >= 2 && p.front() == '"') p = p.substr(1, p.size() - 2);
      paths.push_back(p);
    } else if (line.rfind("current: ", 0) == 0) {
      currents.push_back(line.substr(9));
    }
  }
  ASSERT_EQ(paths.size(), r.trace.size());
  ASSERT_EQ(currents.size(), r.trace.size());
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    EXPECT_EQ(paths[i], r.trace[i].path) << i;
    EXPECT_EQ(currents[i], std::to_string(static_cast<int>(r.trace[i].current))) << i;
  }
}

// A sink that stalls until released: the queue fills, records are dropped and counted, and the
// mission ticks on exactly as it does with no logger at all (compared on the simulated clock).
TEST(MissionRecorder, AStalledSinkDropsWithACountAndNeverSlowsATick) {
  MockedMission reference("nominal.json");
  ASSERT_EQ(reference.fly(), NodeStatus::SUCCESS);

  std::mutex mutex;
  std::condition_variable cv;
  bool released = false;
  RecorderOptions o;
  o.queue_capacity = 200;
  o.after_write = [&](const std::string&, bt::Nanoseconds) {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait(lock, [&] { return released; });
  };
  const std::string bag = test::scratchPath("stalled.bag");
  MockedMission m("nominal.json");
  std::vector<bt::Nanoseconds> tick_stamps;
  auto rec = makeBagRecorder(m.tree, bag, o);
  ASSERT_EQ(m.fly([&] { tick_stamps.push_back(m.tree.lastTickTime()); }), NodeStatus::SUCCESS);
  const RecorderStats under_pressure = rec->stats();
  {
    std::lock_guard<std::mutex> lock(mutex);
    released = true;
  }
  cv.notify_all();
  rec->close();

  EXPECT_EQ(m.tree.tickCount(), reference.tree.tickCount());
  EXPECT_EQ(m.clock->now(), reference.clock->now());
  EXPECT_EQ(m.trace.compact(), reference.trace.compact());
  for (std::size_t i = 1; i < tick_stamps.size(); ++i)
    EXPECT_EQ(tick_stamps[i] - tick_stamps[i - 1], test::kTickPeriod);
  // The writer took at most one full queue before it stalled; the queue then filled once more
  // and everything after that was dropped, and counted.
  EXPECT_LE(under_pressure.enqueued, 2 * o.queue_capacity + 1);
  EXPECT_GT(under_pressure.dropped, 0u);
  const RecorderStats s = rec->stats();
  EXPECT_EQ(s.written, s.enqueued);
  EXPECT_EQ(s.high_water, o.queue_capacity);
  std::cout << "[ stalled sink ] " << m.tree.tickCount() << " ticks, " << s.enqueued << " records written, "
            << s.dropped << " dropped (capacity " << s.capacity << ")\n";
  const MissionLog log = readMissionBag(bag);
  ASSERT_TRUE(log.logger.has_value());
  EXPECT_EQ(log.logger->dropped, s.dropped);
}

TEST(MissionRecorder, NoMasterAndNoDiskLeaveTheMissionAlone) {
  MockedMission reference("nominal.json");
  ASSERT_EQ(reference.fly(), NodeStatus::SUCCESS);
  MockedMission m("nominal.json");
  RecorderOptions o;
  o.publish = true;  // no ros::init in this process: reported, topics disabled
  o.bag_path = "/nonexistent-dir/x.bag";
  MissionRecorder rec(m.tree, o);
  ASSERT_EQ(m.fly(), NodeStatus::SUCCESS);
  rec.close();
  EXPECT_EQ(m.tree.tickCount(), reference.tree.tickCount());
  EXPECT_NE(rec.stats().error, "");
  EXPECT_EQ(rec.stats().dropped, 0u);
}

TEST(MissionRecorder, ServiceCallsAreLoggedThroughTheServicesInterface) {
  const std::string bag = test::scratchPath("calls.bag");
  MockedMission m("nominal.json");
  auto rec = makeBagRecorder(m.tree, bag);
  services::ServiceCallLogger& logger = *rec;  // what services/ code sees: no ROS header
  int calls = 0;
  m.fly([&] {
    if (m.tree.tickCount() % 50 == 0)
      services::loggedCall(
          logger, *m.clock, "gripper/state", "mission/Grasp", "query", [&] { return ++calls; },
          [](int n) { return "closed #" + std::to_string(n); }, [](int n) { return n % 2 == 1; });
  });
  rec->close();
  const MissionLog log = readMissionBag(bag);
  ASSERT_EQ(static_cast<int>(log.service_calls.size()), calls);
  ASSERT_GT(calls, 2);
  EXPECT_EQ(log.service_calls[0].service, "gripper/state");
  EXPECT_EQ(log.service_calls[0].caller, "mission/Grasp");
  EXPECT_EQ(log.service_calls[0].request, "query");
  EXPECT_EQ(log.service_calls[0].response, "closed #1");
  EXPECT_TRUE(log.service_calls[0].ok);
  EXPECT_FALSE(log.service_calls[1].ok);
  EXPECT_EQ(log.service_calls[1].stamp, 99 * test::kTickPeriod);
  EXPECT_EQ(log.service_calls[1].tick, 100u);
}

// kill -9 of a process in the middle of writing a bag: `rosbag reindex` recovers a prefix of the
// mission, in order.
TEST(MissionRecorder, AKilledWriterLeavesABagThatRosbagReindexRecovers) {
  test::prepareRosToolEnvironment();
  const std::string bag = test::scratchPath("killed.bag");
  std::filesystem::remove(test::scratchPath("killed.orig.bag"));
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    execl(DRONEBEE_BAG_CRASH_WRITER, DRONEBEE_BAG_CRASH_WRITER, bag.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  std::string line;
  char c;
  while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
  ASSERT_EQ(line.rfind("ready", 0), 0u) << line;
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  close(out[0]);
  EXPECT_TRUE(WIFSIGNALED(status));

  EXPECT_THROW(readMissionBag(bag), std::runtime_error);  // unindexed
  int rc = -1;
  const std::string reindex = test::capture("rosbag reindex " + bag + " 2>&1", &rc);
  ASSERT_EQ(rc, 0) << reindex;
  const MissionLog log = readMissionBag(bag);

  MockedMission m("nominal.json");
  m.fly();
  const auto& full = m.trace.transitions();
  ASSERT_GT(log.transitions.size(), 100u);
  ASSERT_LT(log.transitions.size(), full.size());  // the chunk being filled is lost
  std::vector<bt::RecordedTransition> prefix(full.begin(), full.begin() + static_cast<long>(log.transitions.size()));
  expectSameTrace(prefix, log.transitions);
  std::cout << "[ reindex ] recovered " << log.transitions.size() << " of " << full.size() << " status changes\n";
}

}  // namespace
}  // namespace dronebee::ros
