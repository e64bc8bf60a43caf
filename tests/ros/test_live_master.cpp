// Over a real master on loopback (CTest starts roscore on a private port: label ros_master): the
// recorder publishes the mission on the /dronebee topics and a subscriber sees every status
// change in order, and the latched tree.
#include <dronebee_msgs/BehaviorTree.h>
#include <dronebee_msgs/StatusChange.h>
#include <dronebee_msgs/TickSummary.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <mutex>

#include "ros/mission_recorder.hpp"
#include "tests/ros/ros_test_util.hpp"

namespace dronebee::ros {
namespace {

TEST(LiveMaster, TopicsCarryEveryTransitionInOrder) {
  ::ros::NodeHandle nh;
  std::mutex mutex;
  std::vector<dronebee_msgs::StatusChange> changes;
  std::vector<std::string> trees;
  std::size_t ticks = 0;
  auto on_change = nh.subscribe<dronebee_msgs::StatusChange>("/dronebee/status_change", 100000,
                                                             [&](const dronebee_msgs::StatusChange::ConstPtr& m) {
                                                               std::lock_guard<std::mutex> l(mutex);
                                                               changes.push_back(*m);
                                                             });
  auto on_tree = nh.subscribe<dronebee_msgs::BehaviorTree>("/dronebee/tree", 10,
                                                           [&](const dronebee_msgs::BehaviorTree::ConstPtr& m) {
                                                             std::lock_guard<std::mutex> l(mutex);
                                                             trees.push_back(m->main_tree_id);
                                                           });
  auto on_tick = nh.subscribe<dronebee_msgs::TickSummary>("/dronebee/tick", 100000,
                                                          [&](const dronebee_msgs::TickSummary::ConstPtr&) {
                                                            std::lock_guard<std::mutex> l(mutex);
                                                            ++ticks;
                                                          });
  ::ros::AsyncSpinner spinner(1);
  spinner.start();

  test::MockedMission m("nominal.json");
  RecorderOptions o;
  o.publish = true;
  o.wait_for_subscribers = 1;
  o.subscriber_topics = {"/status_change", "/tick"};
  o.subscriber_wait_s = 30;
  o.publisher_queue = 100000;  // the whole mission is published in one burst after the wait
  MissionRecorder rec(m.tree, o);
  ASSERT_EQ(m.fly(), bt::NodeStatus::SUCCESS);
  rec.close();
  EXPECT_EQ(rec.stats().error, "");
  EXPECT_EQ(rec.stats().dropped, 0u);

  const auto& trace = m.trace.transitions();
  const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(30.0);
  for (;;) {
    {
      std::lock_guard<std::mutex> l(mutex);
      if (changes.size() >= trace.size() && ticks >= m.tree.tickCount()) break;
    }
    if (::ros::WallTime::now() > deadline) break;
    ::ros::WallDuration(0.01).sleep();
  }
  std::lock_guard<std::mutex> l(mutex);
  ASSERT_EQ(changes.size(), trace.size());
  EXPECT_EQ(ticks, m.tree.tickCount());
  for (std::size_t i = 0; i < trace.size(); ++i) {
    EXPECT_EQ(changes[i].path, trace[i].path) << i;
    EXPECT_EQ(changes[i].tick, trace[i].tick) << i;
    EXPECT_EQ(changes[i].current, static_cast<std::uint8_t>(trace[i].current)) << i;
    EXPECT_EQ(static_cast<bt::Nanoseconds>(changes[i].stamp.toNSec()), trace[i].stamp) << i;
  }
  ASSERT_EQ(trees.size(), 1u);
  EXPECT_EQ(trees[0], "Harvest");
}

}  // namespace
}  // namespace dronebee::ros

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ::ros::init(argc, argv, "dronebee_live_test", ::ros::init_options::NoSigintHandler);
  return RUN_ALL_TESTS();
}
