// dronebee_mission: the onboard MissionCore (EKF, perception + fruit map, flight controller,
// gripper judge, safety inputs, leaves, tree) on ROS topics. Parameters: the mission YAML and its
// overrides (see node_config.hpp). In lockstep with dronebee_sim it runs one control period per
// SimStep, once that period's sensor messages are all in (their counts are in the SimStep), at
// the SimStep's time, and answers with the AttitudeCommand, the gripper commands and a
// ControlStep. The core's clock is that time (= /clock); /use_sim_time should be true so that
// ROS tools agree (a warning otherwise). Publishes the estimated pose, odometry, detections, the
// fruit map (MarkerArray), the recorder topics (tree, status changes, ticks, blackboard, service
// calls) and, at the end, the latched mission report. Kill switch: std_msgs/Bool, latched.
#include <dronebee_msgs/ControlStep.h>
#include <dronebee_msgs/SimStep.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>

#include <chrono>
#include <deque>
#include <sstream>

#include "ros/mission_recorder.hpp"
#include "ros/msg_conversions.hpp"
#include "ros/nodes/lockstep.hpp"
#include "ros/nodes/node_config.hpp"
#include "ros/nodes/topics.hpp"
#include "runtime/mission_core.hpp"

namespace dr = dronebee::ros;
namespace rt = dronebee::runtime;
using dronebee::bt::Nanoseconds;

namespace {

struct Inbox {
  std::deque<dronebee_msgs::SimStep> steps;
  std::deque<sensor_msgs::Imu> imu;
  std::deque<geometry_msgs::PoseWithCovarianceStamped> poses;
  std::deque<dronebee_msgs::GripperFeedback> feedback;
  std::deque<sensor_msgs::Image> color, depth;
  std::deque<sensor_msgs::BatteryState> battery;
  bool kill = false;
};

template <class M, class F>
::ros::Subscriber subscribe(::ros::NodeHandle& nh, const char* topic, std::uint32_t queue, F f) {
  return nh.subscribe<M>(topic, queue, [f](const typename M::ConstPtr& m) { f(*m); }, ::ros::VoidConstPtr(),
                         ::ros::TransportHints().tcpNoDelay());
}

int run() {
  ::ros::NodeHandle nh, pnh("~");
  const dr::NodeMission nm = dr::loadNodeMission(pnh);
  const auto& c = nm.config;
  bool use_sim_time = false;
  if (!::ros::param::get("/use_sim_time", use_sim_time) || !use_sim_time)
    ROS_WARN("dronebee_mission: /use_sim_time is not true; messages are stamped with the simulator's time anyway");

  auto clock = std::make_shared<dronebee::bt::SimClock>();
  rt::MissionCore core(c, rt::onboardGeometryFromFiles(c.vehicle, c.sensors), clock, nm.tree_override);
  core.recordDetections(true);

  dr::RecorderOptions ro;
  ro.publish = true;
  pnh.getParam("bag", ro.bag_path);  // also write the recorder's bag (empty: topics only)
  dr::MissionRecorder recorder(core.tree(), ro);
  core.setServiceCallLogger(&recorder);

  auto pub_cmd = nh.advertise<dronebee_msgs::AttitudeCommand>(dr::topics::kAttitudeCommand, 1000);
  auto pub_grip = nh.advertise<std_msgs::Float64>(dr::topics::kGripperCommand, 1000);
  auto pub_step = nh.advertise<dronebee_msgs::ControlStep>(dr::topics::kControlStep, 1000);
  // Estimated pose, odometry, detections, fruit map and report go through the recorder: published
  // from its thread (never slowing the loop) and written to the bag when there is one.

  Inbox in;
  auto s1 = subscribe<dronebee_msgs::SimStep>(nh, dr::topics::kSimStep, 1000, [&](const auto& m) { in.steps.push_back(m); });
  auto s2 = subscribe<sensor_msgs::Imu>(nh, dr::topics::kImu, 10000, [&](const auto& m) { in.imu.push_back(m); });
  auto s3 = subscribe<geometry_msgs::PoseWithCovarianceStamped>(nh, dr::topics::kSlamLikePose, 1000,
                                                                [&](const auto& m) { in.poses.push_back(m); });
  auto s4 = subscribe<dronebee_msgs::GripperFeedback>(nh, dr::topics::kGripperFeedback, 1000,
                                                      [&](const auto& m) { in.feedback.push_back(m); });
  auto s5 = subscribe<sensor_msgs::Image>(nh, dr::topics::kColor, 100, [&](const auto& m) { in.color.push_back(m); });
  auto s6 = subscribe<sensor_msgs::Image>(nh, dr::topics::kDepth, 100, [&](const auto& m) { in.depth.push_back(m); });
  auto s7 = subscribe<sensor_msgs::BatteryState>(nh, dr::topics::kBattery, 1000,
                                                 [&](const auto& m) { in.battery.push_back(m); });
  auto s8 = subscribe<std_msgs::Bool>(nh, dr::topics::kKillSwitch, 10, [&](const auto& m) { in.kill = in.kill || m.data; });

  // The simulator must hear our first answer: wait until it subscribed to all three.
  double connect_timeout = 60;
  pnh.getParam("connect_timeout", connect_timeout);
  auto connected = [&] {
    return pub_cmd.getNumSubscribers() >= 1 && pub_grip.getNumSubscribers() >= 1 && pub_step.getNumSubscribers() >= 1;
  };
  if (!dr::spinUntil(connected, connect_timeout)) {
    ROS_ERROR("dronebee_mission: no dronebee_sim connected within %.0f s (wall)", connect_timeout);
    return 3;
  }
  ROS_INFO("dronebee_mission: simulator connected; tree %s", core.tree().mainTreeId().c_str());

  const auto wall0 = std::chrono::steady_clock::now();
  double map_period_s = 0.5;
  pnh.getParam("fruit_map_period", map_period_s);
  Nanoseconds next_map = 0;
  std::string outcome;
  int rc = 0;
  while (::ros::ok()) {
    // Everything the simulator sent for this period: the SimStep and the messages it counts.
    auto complete = [&] {
      if (in.steps.empty()) return false;
      const auto& s = in.steps.front();
      return in.imu.size() >= s.imu && in.poses.size() >= s.poses && in.feedback.size() >= s.gripper_feedback &&
             in.color.size() >= s.rgbd && in.depth.size() >= s.rgbd && in.battery.size() >= s.battery;
    };
    if (!dr::spinUntil(complete, nm.step_timeout_s)) {
      if (!::ros::ok()) break;
      ROS_ERROR("dronebee_mission: no complete SimStep after t = %.3f s within %.1f s (wall)",
                dronebee::bt::toSeconds(clock->now()), nm.step_timeout_s);
      outcome = "simulator lost";
      rc = 3;
      break;
    }
    const dronebee_msgs::SimStep s = in.steps.front();
    in.steps.pop_front();
    for (std::uint32_t i = 0; i < s.imu; ++i, in.imu.pop_front()) core.addImu(dr::fromMsg(in.imu.front()));
    for (std::uint32_t i = 0; i < s.poses; ++i, in.poses.pop_front()) core.addPose(dr::fromMsg(in.poses.front()));
    for (std::uint32_t i = 0; i < s.gripper_feedback; ++i, in.feedback.pop_front())
      core.addGripperFeedback(dr::fromMsg(in.feedback.front()));
    std::vector<dronebee::services::RgbdFrame> frames(s.rgbd);
    for (auto& f : frames) {
      f.color = dr::fromMsg(in.color.front());
      f.depth = dr::depthFromMsg(in.depth.front());
      in.color.pop_front();
      in.depth.pop_front();
    }
    core.addRgbd(frames);
    for (std::uint32_t i = 0; i < s.battery; ++i, in.battery.pop_front()) core.setBattery(dr::fromMsg(in.battery.front()));

    const Nanoseconds t = dr::fromRosTime(s.stamp);
    clock->set(t);
    core.setKillSwitch(in.kill);
    const rt::ControlOutput out = core.control();

    dronebee_msgs::ControlStep step;
    step.stamp = s.stamp;
    step.tree_status = static_cast<std::uint8_t>(out.status);
    auto cmd = dr::toMsg(out.command, out.command_valid, out.armed);
    cmd.header.stamp = s.stamp;
    pub_cmd.publish(cmd);
    if (out.gripper_target) {
      std_msgs::Float64 g;
      g.data = *out.gripper_target;
      pub_grip.publish(g);
      step.gripper_commands = 1;
    }
    const auto estimate = core.estimate();
    recorder.logCommand(t, out.command, out.command_valid, out.armed);  // bag only
    if (estimate.health != dronebee::services::LocalizationHealth::kUninitialized) {
      recorder.logPose("estimated_pose", t, estimate.state.pose);
      recorder.logOdometry(t, estimate);
    }
    for (const auto& d : core.takeDetections()) recorder.logDetections(d.stamp, d.detections, core.detectorName());
    if (t >= next_map) {
      recorder.logFruitMap(t, core.fruitMap().instances(true));
      next_map = t + dronebee::bt::fromSeconds(map_period_s);
    }

    if (!s.crash.empty()) outcome = s.crash;
    else if (out.status == dronebee::bt::NodeStatus::SUCCESS || out.status == dronebee::bt::NodeStatus::FAILURE)
      outcome = std::string(dronebee::bt::toString(out.status));
    else if (dronebee::bt::toSeconds(t) >= c.time_limit_s)
      outcome = "time limit";
    step.done = !outcome.empty();
    pub_step.publish(step);
    if (step.done) break;
  }
  core.halt();
  rt::MissionReport report = core.report(outcome.empty() ? "interrupted" : outcome);
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::ostringstream summary;
  report.print(summary);
  recorder.logReport(clock->now(), report.outcome, summary.str(), report.toJson());
  core.setServiceCallLogger(nullptr);
  recorder.close();
  const auto rs = recorder.stats();
  ROS_INFO_STREAM("dronebee_mission: " << summary.str() << "recorder: " << rs.written << " records, " << rs.dropped
                                       << " dropped" << (rs.error.empty() ? "" : ", error: " + rs.error));
  dr::spinUntil([] { return false; }, 0.5);  // the latched report and the last messages leave first
  if (rc) return rc;
  return report.outcome == "SUCCESS" ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "dronebee_mission");
  try {
    return run();
  } catch (const std::exception& e) {
    ROS_FATAL("dronebee_mission: %s", e.what());
    return 2;
  }
}
