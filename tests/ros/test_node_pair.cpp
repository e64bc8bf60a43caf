// dronebee_sim + dronebee_mission over a real master on loopback (CTest's roscore fixture):
// `roslaunch dronebee_ros harvest.launch apples:=1` flies a one-apple mission in lockstep and ends
// by itself, with the report SimMission gives (the simulator's truth merged in: grasp kinds, the
// rig); a subscriber here sees the mission report, the simulator's truth, and the standard topics
// on the way; the kill switch topic lands it; free-running (lockstep:=false, the mission on
// /clock as on the drone) the pair still flies the mission to its end; and a simulator with no
// mission says so and exits instead of hanging.
#include <dronebee_msgs/MissionReport.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <future>
#include <mutex>
#include <sstream>
#include <thread>

#include "runtime/sim/sim_mission.hpp"
#include "tests/ros/ros_test_util.hpp"

namespace dronebee::ros {
namespace {

/// A number of a flat JSON object ("key":value), NaN when absent.
double jsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

/// The harvest summary without its first line (outcome, simulated and wall time) and the flight
/// line (energy and battery, compared as numbers): what must match between two runs of a mission.
std::string summaryBody(const std::string& summary) {
  std::istringstream in(summary);
  std::string line, body;
  while (std::getline(in, line))
    if (line.rfind("outcome", 0) != 0 && line.rfind("flight", 0) != 0) body += line + "\n";
  return body;
}

/// What one `roslaunch dronebee_ros harvest.launch` of the pair left: its exit status and output.
struct LaunchResult {
  int status = -1;
  std::string out;
};

/// Launches the pair (`args` after harvest.launch), logging to `log_name` in the scratch folder; the
/// nodes are required="true", so the launch ends when the mission does (the timeout only guards a
/// hang). Then waits up to 10 s of wall time for `arrived()` (latched topics reach a late
/// subscriber too, roscpp needs a moment) and clears the /use_sim_time the launch set on the shared
/// master.
LaunchResult launchPair(const std::string& args, const std::string& log_name, const std::function<bool()>& arrived) {
  test::prepareRosToolEnvironment();
  const std::string log = test::scratchPath(log_name);
  LaunchResult r;
  test::capture("timeout 240 roslaunch dronebee_ros harvest.launch " + args + " >" + log + " 2>&1", &r.status);
  r.out = test::capture("cat " + log);
  const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(10.0);
  while (::ros::WallTime::now() < deadline && !arrived()) ::ros::WallDuration(0.05).sleep();
  ::ros::param::del("/use_sim_time");
  return r;
}

TEST(NodePair, OneAppleMissionOverLoopback) {
  ::ros::NodeHandle nh;
  std::mutex mutex;
  std::optional<dronebee_msgs::MissionReport> report;
  std::optional<std::string> truth;
  std::atomic<int> imu{0}, estimated{0}, odometry{0}, maps{0}, clocks{0};
  auto s1 = nh.subscribe<dronebee_msgs::MissionReport>("/dronebee/mission_report", 10,
                                                       [&](const dronebee_msgs::MissionReport::ConstPtr& m) {
                                                         std::lock_guard<std::mutex> l(mutex);
                                                         report = *m;
                                                       });
  auto s2 = nh.subscribe<std_msgs::String>("/dronebee/sim/truth", 10, [&](const std_msgs::String::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex);
    truth = m->data;
  });
  auto s3 = nh.subscribe<sensor_msgs::Imu>("/dronebee/imu", 10000, [&](const sensor_msgs::Imu::ConstPtr&) { ++imu; });
  geometry_msgs::PoseStamped last_estimate, last_truth;
  auto s4 = nh.subscribe<geometry_msgs::PoseStamped>("/dronebee/vehicle/estimated_pose", 10000,
                                                     [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
                                                       ++estimated;
                                                       std::lock_guard<std::mutex> l(mutex);
                                                       last_estimate = *m;
                                                     });
  auto s8 = nh.subscribe<geometry_msgs::PoseStamped>("/dronebee/vehicle/true_pose", 10000,
                                                     [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
                                                       std::lock_guard<std::mutex> l(mutex);
                                                       last_truth = *m;
                                                     });
  auto s5 = nh.subscribe<nav_msgs::Odometry>("/dronebee/odometry", 10000,
                                             [&](const nav_msgs::Odometry::ConstPtr&) { ++odometry; });
  auto s6 = nh.subscribe<visualization_msgs::MarkerArray>(
      "/dronebee/fruit_map", 100, [&](const visualization_msgs::MarkerArray::ConstPtr&) { ++maps; });
  auto s7 =
      nh.subscribe<rosgraph_msgs::Clock>("/clock", 10000, [&](const rosgraph_msgs::Clock::ConstPtr&) { ++clocks; });
  ::ros::AsyncSpinner spinner(1);
  spinner.start();

  // The same mission in one process (what `dronebee run --apples 1` flies), meanwhile.
  auto in_process = std::async(std::launch::async, [] {
    auto config = runtime::loadMissionConfig(std::string(DRONEBEE_SOURCE_DIR) + "/configs/missions/harvest_sim.yaml");
    config.apple_count = 1;
    runtime::SimMission mission(config);
    return mission.run();
  });

  const auto [status, out] = launchPair("apples:=1", "node_pair_launch.txt", [&] {
    std::lock_guard<std::mutex> l(mutex);
    return report && truth;
  });
  EXPECT_EQ(status, 0) << out;
  std::lock_guard<std::mutex> l(mutex);
  ASSERT_TRUE(report.has_value()) << out;
  EXPECT_EQ(report->outcome, "SUCCESS") << report->summary;
  EXPECT_NE(report->summary.find("== Harvest summary =="), std::string::npos);
  EXPECT_NE(report->json.find("\"delivered\":1"), std::string::npos) << report->json;
  ASSERT_TRUE(truth.has_value()) << out;
  // The simulator's ground truth: the one apple of the rig is in the basket.
  EXPECT_NE(truth->find("\"apples_in_world\":1"), std::string::npos) << *truth;
  EXPECT_NE(truth->find("\"delivered\":1"), std::string::npos) << *truth;
  EXPECT_NE(truth->find("\"crash\":\"\""), std::string::npos) << *truth;
  // 400 Hz IMU and 100 Hz estimate over a mission of ~25 s simulated; the map at 2 Hz.
  EXPECT_GT(imu.load(), 5000);
  EXPECT_GT(estimated.load(), 1000);
  EXPECT_GT(odometry.load(), 1000);
  // Landed where the estimate says (both in the world frame; the EKF's error stays centimetric).
  const double dx = last_estimate.pose.position.x - last_truth.pose.position.x;
  const double dy = last_estimate.pose.position.y - last_truth.pose.position.y;
  const double dz = last_estimate.pose.position.z - last_truth.pose.position.z;
  EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 0.1);
  EXPECT_GT(maps.load(), 10);
  EXPECT_GT(clocks.load(), 1000);

  // Lockstep with the simulator's truth merged in, the pair's report is SimMission's: the rig,
  // detections, attempts with their times, grasp kinds and misses, delivered, dropped, the
  // localization notes; flight time exact, energy to one period's draw (the simulator steps once
  // more after the last control period in one process).
  const runtime::MissionReport ref = in_process.get();
  std::ostringstream ref_summary;
  ref.print(ref_summary);
  EXPECT_EQ(report->outcome, ref.outcome);
  EXPECT_EQ(summaryBody(report->summary), summaryBody(ref_summary.str())) << report->summary << ref_summary.str();
  EXPECT_NE(report->summary.find("1 in the rig"), std::string::npos) << report->summary;
  ASSERT_GE(ref.attempts.size(), 1u);
  EXPECT_NE(ref.attempts.front().grasp, "");
  EXPECT_NEAR(jsonNumber(report->json, "flight_time_s"), ref.flight_time_s, 1e-9);
  EXPECT_NEAR(jsonNumber(report->json, "energy_wh"), ref.energy_wh, 0.01);
  EXPECT_NEAR(jsonNumber(report->json, "battery_end"), ref.battery_end, 1e-3);
}

TEST(NodePair, KillSwitchTopicLandsAndDisarms) {
  // The ground station presses the kill switch (std_msgs/Bool on /dronebee/kill_switch) once the
  // mission's clock passes 8 s (the first approach): the tree's guard fails, SafeLanding lands.
  ::ros::NodeHandle nh;
  auto kill = nh.advertise<std_msgs::Bool>("/dronebee/kill_switch", 1, /*latch=*/true);
  std::mutex mutex;
  std::optional<dronebee_msgs::MissionReport> report;
  geometry_msgs::PoseStamped last_truth;
  std::atomic<bool> pressed{false};
  auto s1 = nh.subscribe<dronebee_msgs::MissionReport>("/dronebee/mission_report", 10,
                                                       [&](const dronebee_msgs::MissionReport::ConstPtr& m) {
                                                         std::lock_guard<std::mutex> l(mutex);
                                                         report = *m;
                                                       });
  auto s2 = nh.subscribe<geometry_msgs::PoseStamped>("/dronebee/vehicle/true_pose", 10000,
                                                     [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
                                                       std::lock_guard<std::mutex> l(mutex);
                                                       last_truth = *m;
                                                     });
  auto s3 = nh.subscribe<rosgraph_msgs::Clock>("/clock", 10000, [&](const rosgraph_msgs::Clock::ConstPtr& m) {
    if (m->clock.toSec() >= 8.0 && !pressed.exchange(true)) {
      std_msgs::Bool b;
      b.data = true;
      kill.publish(b);
    }
  });
  ::ros::AsyncSpinner spinner(1);
  spinner.start();
  const auto [status, out] = launchPair("apples:=1", "node_pair_kill.txt", [&] {
    std::lock_guard<std::mutex> l(mutex);
    return report.has_value();
  });
  EXPECT_EQ(status, 0) << out;
  std::lock_guard<std::mutex> l(mutex);
  EXPECT_TRUE(pressed.load());
  ASSERT_TRUE(report.has_value()) << out;
  EXPECT_EQ(report->outcome, "FAILURE") << report->summary;
  EXPECT_NE(report->json.find("\"delivered\":0"), std::string::npos) << report->json;
  EXPECT_LT(last_truth.pose.position.z, 0.45);  // on the ground (the skids' height), disarmed by the tree
}

TEST(NodePair, FreeRunningPairFliesTheMissionToItsEnd) {
  // lockstep:=false: the simulator steps at real time whatever the mission does, holding its last
  // command; the mission runs a control period every 10 ms of /clock on whatever has arrived.
  // Not deterministic (it depends on scheduling), so the outcome is checked loosely: the tree ends
  // by itself (no time limit, no crash, no lost clock), the vehicle flew and ends on the ground,
  // and the report carries the simulator's truth (the rig, every attempt's grasp kind, delivered
  // and dropped as the simulator's final truth has them). The lockstep case checks the rest.
  ::ros::NodeHandle nh;
  std::mutex mutex;
  std::optional<dronebee_msgs::MissionReport> report;
  std::optional<std::string> truth;
  geometry_msgs::PoseStamped last_truth;
  double max_z = 0;
  auto s1 = nh.subscribe<dronebee_msgs::MissionReport>("/dronebee/mission_report", 10,
                                                       [&](const dronebee_msgs::MissionReport::ConstPtr& m) {
                                                         std::lock_guard<std::mutex> l(mutex);
                                                         report = *m;
                                                       });
  auto s2 = nh.subscribe<std_msgs::String>("/dronebee/sim/truth", 10, [&](const std_msgs::String::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex);
    truth = m->data;
  });
  auto s3 = nh.subscribe<geometry_msgs::PoseStamped>("/dronebee/vehicle/true_pose", 10000,
                                                     [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
                                                       std::lock_guard<std::mutex> l(mutex);
                                                       last_truth = *m;
                                                       max_z = std::max(max_z, m->pose.position.z);
                                                     });
  ::ros::AsyncSpinner spinner(1);
  spinner.start();
  const auto [status, out] = launchPair("apples:=1 lockstep:=false", "node_pair_free.txt", [&] {
    std::lock_guard<std::mutex> l(mutex);
    return report && truth;
  });
  EXPECT_EQ(status, 0) << out;
  std::lock_guard<std::mutex> l(mutex);
  EXPECT_NE(out.find("free-running on /clock time"), std::string::npos) << out;
  ASSERT_TRUE(report.has_value()) << out;
  EXPECT_TRUE(report->outcome == "SUCCESS" || report->outcome == "FAILURE") << report->summary;
  EXPECT_NE(report->summary.find("1 in the rig"), std::string::npos) << report->summary;
  // Not "at least one attempt": 1 of 6 free runs ended FAILURE with nothing detected (docs/ros).
  EXPECT_EQ(report->json.find("\"grasp\":\"\""), std::string::npos) << report->summary;  // every kind known
  EXPECT_GT(jsonNumber(report->json, "flight_time_s"), 5.0) << report->summary;
  EXPECT_GT(jsonNumber(report->json, "energy_wh"), 0.5) << report->summary;
  ASSERT_TRUE(truth.has_value()) << out;
  EXPECT_NE(truth->find("\"crash\":\"\""), std::string::npos) << *truth;
  EXPECT_EQ(jsonNumber(*truth, "delivered"), jsonNumber(report->json, "delivered")) << *truth << report->json;
  EXPECT_EQ(jsonNumber(*truth, "dropped"), jsonNumber(report->json, "dropped")) << *truth << report->json;
  EXPECT_GT(max_z, 0.8);                        // it flew
  EXPECT_LT(last_truth.pose.position.z, 0.45);  // and landed
  std::printf("free-running pair: %s\n%s\n", report->summary.c_str(), truth->c_str());
}

TEST(NodePair, SimulatorWithoutMissionReportsAndExits) {
  test::prepareRosToolEnvironment();
  int status = -1;
  const std::string out = test::capture(
      "timeout 60 rosrun dronebee_ros dronebee_sim __name:=lonely_sim _connect_timeout:=1.0 2>&1", &status);
  EXPECT_EQ(status, 3) << out;
  EXPECT_NE(out.find("no dronebee_mission connected"), std::string::npos) << out;
}

}  // namespace
}  // namespace dronebee::ros

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ::ros::init(argc, argv, "test_node_pair", ::ros::init_options::AnonymousName);
  return RUN_ALL_TESTS();
}
