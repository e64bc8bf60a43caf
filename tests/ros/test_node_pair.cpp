// dronebee_sim + dronebee_mission over a real master on loopback (CTest's roscore fixture):
// `roslaunch dronebee_ros harvest.launch apples:=1` flies a one-apple mission in lockstep and ends
// by itself; a subscriber here sees the mission report, the simulator's truth, and the standard
// topics on the way; the kill switch topic lands it; and a simulator with no mission says so and
// exits instead of hanging.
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
#include <mutex>
#include <thread>

#include "runtime/sim_mission.hpp"
#include "tests/ros/ros_test_util.hpp"

namespace dronebee::ros {
namespace {

TEST(NodePair, OneAppleMissionOverLoopback) {
  ::ros::NodeHandle nh;
  std::mutex mutex;
  std::optional<dronebee_msgs::MissionReport> report;
  std::optional<std::string> truth;
  std::atomic<int> imu{0}, estimated{0}, odometry{0}, maps{0}, clocks{0};
  auto s1 = nh.subscribe<dronebee_msgs::MissionReport>("/dronebee/mission_report", 10,
      [&](const dronebee_msgs::MissionReport::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); report = *m; });
  auto s2 = nh.subscribe<std_msgs::String>("/dronebee/sim/truth", 10,
      [&](const std_msgs::String::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); truth = m->data; });
  auto s3 = nh.subscribe<sensor_msgs::Imu>("/dronebee/imu", 10000, [&](const sensor_msgs::Imu::ConstPtr&) { ++imu; });
  geometry_msgs::PoseStamped last_estimate, last_truth;
  auto s4 = nh.subscribe<geometry_msgs::PoseStamped>("/dronebee/vehicle/estimated_pose", 10000,
      [&](const geometry_msgs::PoseStamped::ConstPtr& m) { ++estimated; std::lock_guard<std::mutex> l(mutex); last_estimate = *m; });
  auto s8 = nh.subscribe<geometry_msgs::PoseStamped>("/dronebee/vehicle/true_pose", 10000,
      [&](const geometry_msgs::PoseStamped::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); last_truth = *m; });
  auto s5 = nh.subscribe<nav_msgs::Odometry>("/dronebee/odometry", 10000, [&](const nav_msgs::Odometry::ConstPtr&) { ++odometry; });
  auto s6 = nh.subscribe<visualization_msgs::MarkerArray>("/dronebee/fruit_map", 100,
      [&](const visualization_msgs::MarkerArray::ConstPtr&) { ++maps; });
  auto s7 = nh.subscribe<rosgraph_msgs::Clock>("/clock", 10000, [&](const rosgraph_msgs::Clock::ConstPtr&) { ++clocks; });
  ::ros::AsyncSpinner spinner(1);
  spinner.start();

  test::prepareRosToolEnvironment();
  const std::string log = test::scratchPath("node_pair_launch.txt");
  int status = -1;
  // required="true" nodes: the launch ends when the mission does. The timeout only guards a hang.
  test::capture("timeout 240 roslaunch dronebee_ros harvest.launch apples:=1 >" + log + " 2>&1", &status);
  const std::string out = test::capture("cat " + log);
  EXPECT_EQ(status, 0) << out;
  // Latched topics reach a late subscriber too; give roscpp a moment to deliver.
  const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(10.0);
  while (::ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(mutex);
      if (report && truth) break;
    }
    ::ros::WallDuration(0.05).sleep();
  }
  ::ros::param::del("/use_sim_time");  // the launch set it on the shared master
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
      [&](const dronebee_msgs::MissionReport::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); report = *m; });
  auto s2 = nh.subscribe<geometry_msgs::PoseStamped>("/dronebee/vehicle/true_pose", 10000,
      [&](const geometry_msgs::PoseStamped::ConstPtr& m) { std::lock_guard<std::mutex> l(mutex); last_truth = *m; });
  auto s3 = nh.subscribe<rosgraph_msgs::Clock>("/clock", 10000, [&](const rosgraph_msgs::Clock::ConstPtr& m) {
    if (m->clock.toSec() >= 8.0 && !pressed.exchange(true)) {
      std_msgs::Bool b;
      b.data = true;
      kill.publish(b);
    }
  });
  ::ros::AsyncSpinner spinner(1);
  spinner.start();
  test::prepareRosToolEnvironment();
  const std::string log = test::scratchPath("node_pair_kill.txt");
  int status = -1;
  test::capture("timeout 240 roslaunch dronebee_ros harvest.launch apples:=1 >" + log + " 2>&1", &status);
  const std::string out = test::capture("cat " + log);
  EXPECT_EQ(status, 0) << out;
  const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(10.0);
  while (::ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(mutex);
      if (report) break;
    }
    ::ros::WallDuration(0.05).sleep();
  }
  ::ros::param::del("/use_sim_time");
  std::lock_guard<std::mutex> l(mutex);
  EXPECT_TRUE(pressed.load());
  ASSERT_TRUE(report.has_value()) << out;
  EXPECT_EQ(report->outcome, "FAILURE") << report->summary;
  EXPECT_NE(report->json.find("\"delivered\":0"), std::string::npos) << report->json;
  EXPECT_LT(last_truth.pose.position.z, 0.45);  // on the ground (the skids' height), disarmed by the tree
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
