// The mission recorder: bag round trip (C++ API and the rosbag / rostopic command-line tools),
// logging under pressure, missing master, unwritable disk, service-call logging, and recovery of
// a bag whose writer was killed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <fstream>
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

// Runs bag_crash_writer (the nominal mission until `until_s` of its clock, see there), and
// kills it with SIGKILL once everything it logged was handed to rosbag: the bag as a crash leaves it.
std::string killedWriterBag(const std::string& name, double until_s, const char* mode) {
  const std::string bag = test::scratchPath(name);
  int out[2];
  EXPECT_EQ(pipe(out), 0);
  const pid_t child = fork();
  if (child == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    const std::string until = std::to_string(until_s);
    execl(DRONEBEE_BAG_CRASH_WRITER, DRONEBEE_BAG_CRASH_WRITER, bag.c_str(), until.c_str(), mode,
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  std::string line;
  char c;
  while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
  EXPECT_EQ(line.rfind("ready", 0), 0u) << line;
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  close(out[0]);
  EXPECT_TRUE(WIFSIGNALED(status));
  return bag;
}

std::vector<bt::RecordedTransition> nominalTrace() {
  MockedMission m("nominal.json");
  m.fly();
  return m.trace.transitions();
}

void expectPrefixOfNominal(const MissionLog& log) {
  const auto full = nominalTrace();
  ASSERT_LE(log.transitions.size(), full.size());
  std::vector<bt::RecordedTransition> prefix(full.begin(), full.begin() + static_cast<long>(log.transitions.size()));
  expectSameTrace(prefix, log.transitions);
}

// kill -9 of a process in the middle of writing a bag (small uncompressed chunks): `dronebee
// review` reads the unindexed bag without its index, and `rosbag reindex` recovers the same.
TEST(MissionRecorder, AKilledWriterLeavesABagThatRosbagReindexRecovers) {
  test::prepareRosToolEnvironment();
  const std::string bag = killedWriterBag("killed.bag", 0, "small-chunks");
  std::filesystem::remove(test::scratchPath("killed.orig.bag"));

  const MissionLog salvaged = readMissionBag(bag);  // unindexed: read chunk by chunk
  ASSERT_TRUE(salvaged.damage.has_value());
  EXPECT_NE(salvaged.damage->problem.find("not indexed"), std::string::npos) << salvaged.damage->problem;
  EXPECT_GT(salvaged.damage->chunks, 10u);
  int rc = -1;
  const std::string reindex = test::capture("rosbag reindex " + bag + " 2>&1", &rc);
  ASSERT_EQ(rc, 0) << reindex;
  const MissionLog log = readMissionBag(bag);
  EXPECT_FALSE(log.damage.has_value());

  const auto full = nominalTrace();
  ASSERT_GT(log.transitions.size(), 100u);
  ASSERT_LE(log.transitions.size(), full.size());
  expectPrefixOfNominal(log);
  // Reading without the index finds what rosbag's reindex finds (and maybe the unfinished chunk's
  // whole records on top: uncompressed chunks are readable as far as they go).
  EXPECT_GE(salvaged.transitions.size(), log.transitions.size());
  expectPrefixOfNominal(salvaged);
  std::cout << "[ reindex ] recovered " << log.transitions.size() << " of " << full.size()
            << " status changes; without the index " << salvaged.transitions.size() << "\n";
}

// The loss bound, deterministic: chunks of any byte size (LZ4) are closed once they span 1 s of the
// records' clock, so a writer killed at 10.0 s of mission clock loses at most the last second.
TEST(MissionRecorder, SigkillLosesAtMostTheLastSecondOfTheMission) {
  test::prepareRosToolEnvironment();
  constexpr double kKilledAt = 10.0;
  const std::string bag = killedWriterBag("killed_period.bag", kKilledAt, "period");
  const MissionLog log = readMissionBag(bag);
  ASSERT_TRUE(log.damage.has_value());
  EXPECT_LE(log.damage->lost_chunks, 1u);  // the chunk being filled, nothing else
  ASSERT_FALSE(log.transitions.empty());
  ASSERT_FALSE(log.ticks.empty());
  const double last_tick = bt::toSeconds(log.ticks.back().stamp);
  EXPECT_GE(last_tick, kKilledAt - 1.0) << "ticks recovered up to " << last_tick << " s only";
  EXPECT_LE(last_tick, kKilledAt);
  EXPECT_EQ(log.ticks.size(), log.ticks.back().tick);  // every tick up to there, none missing
  expectPrefixOfNominal(log);
  std::cout << "[ sigkill ] killed at " << kKilledAt << " s of clock: recovered up to " << last_tick << " s ("
            << log.ticks.size() << " ticks, " << log.damage->chunks << " chunks)\n";

  // rosbag's own reindex agrees.
  std::filesystem::remove(test::scratchPath("killed_period.orig.bag"));
  int rc = -1;
  const std::string reindex = test::capture("rosbag reindex " + bag + " 2>&1", &rc);
  ASSERT_EQ(rc, 0) << reindex;
  const MissionLog reindexed = readMissionBag(bag);
  EXPECT_FALSE(reindexed.damage.has_value());
  EXPECT_EQ(reindexed.transitions.size(), log.transitions.size());
  EXPECT_EQ(reindexed.ticks.size(), log.ticks.size());
}

// A finished bag cut short (a full disk, an interrupted copy): its index points past its end.
// `dronebee review` reviews what is left, says how to repair it (exit 4), and --recover writes an
// indexed copy that every tool reads.
TEST(MissionRecorder, ATruncatedBagIsReviewedWithTheRepairCommandAndRecovered) {
  test::prepareRosToolEnvironment();
  const RecordedNominal rec = recordNominal("to_truncate.bag");
  const auto size = std::filesystem::file_size(rec.bag);
  std::filesystem::resize_file(rec.bag, size * 6 / 10);

  const MissionLog log = readMissionBag(rec.bag);
  ASSERT_TRUE(log.damage.has_value());
  EXPECT_FALSE(log.damage->problem.empty());
  EXPECT_LE(log.damage->lost_chunks, 1u);
  EXPECT_LT(log.damage->readable_bytes, log.damage->file_bytes + 1);
  ASSERT_GT(log.transitions.size(), 100u);
  EXPECT_LT(log.transitions.size(), rec.trace.size());
  expectPrefixOfNominal(log);

  int rc = -1;
  const std::string review = test::capture(std::string(DRONEBEE_CLI) + " review " + rec.bag + " 2>&1", &rc);
  EXPECT_EQ(rc, 4) << review;
  EXPECT_NE(review.find("`rosbag reindex " + rec.bag + "`"), std::string::npos) << review;
  const std::string fixed = test::scratchPath("truncated.repaired.bag");
  EXPECT_NE(review.find("`dronebee review " + rec.bag + " --recover "), std::string::npos) << review;
  EXPECT_NE(review.find("Timeline"), std::string::npos) << review;
  EXPECT_NE(review.find("bag damaged"), std::string::npos) << review;

  const std::string recover =
      test::capture(std::string(DRONEBEE_CLI) + " review " + rec.bag + " --recover " + fixed + " 2>&1", &rc);
  EXPECT_EQ(rc, 0) << recover;
  EXPECT_NE(recover.find("wrote " + fixed), std::string::npos) << recover;
  const MissionLog repaired = readMissionBag(fixed);
  EXPECT_FALSE(repaired.damage.has_value());
  EXPECT_EQ(repaired.transitions.size(), log.transitions.size());
  EXPECT_EQ(repaired.blackboard.size(), log.blackboard.size());
  EXPECT_EQ(repaired.tree_hash, log.tree_hash);
  test::capture("rosbag info " + fixed + " 2>&1", &rc);
  EXPECT_EQ(rc, 0);

  // An intact bag: exit 0, no warning.
  const RecordedNominal whole = recordNominal("intact.bag");
  const std::string ok = test::capture(std::string(DRONEBEE_CLI) + " review " + whole.bag + " 2>&1", &rc);
  EXPECT_EQ(rc, 0) << ok;
  EXPECT_EQ(ok.find("warning"), std::string::npos) << ok;
  // Not a bag at all: exit 2, says so.
  const std::string junk = test::scratchPath("junk.bag");
  std::ofstream(junk) << "not a bag\n";
  const std::string bad = test::capture(std::string(DRONEBEE_CLI) + " review " + junk + " 2>&1", &rc);
  EXPECT_EQ(rc, 2) << bad;
  EXPECT_NE(bad.find(junk + ": not a rosbag"), std::string::npos) << bad;
}

}  // namespace
}  // namespace dronebee::ros
