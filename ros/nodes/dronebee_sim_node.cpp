// dronebee_sim: the embedded simulator speaking ROS. Publishes /clock (sim time), the IMU, the
// SLAM-like pose sensor, RGB-D (colour, registered depth, camera info), gripper feedback, battery
// and the ground-truth pose; takes the attitude/thrust command, arming and the gripper command.
// Lockstep with dronebee_mission: after each control period it publishes the period's sensor
// messages and a SimStep saying how many; it steps again only once the mission's ControlStep for
// that time (and its commands) are in. No answer within ~step_timeout wall seconds: it says so
// and exits 3 (never hangs). Same config, seed and commands: same run.
#include <dronebee_msgs/AttitudeCommand.h>
#include <dronebee_msgs/ControlStep.h>
#include <dronebee_msgs/SimStep.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>

#include <cmath>
#include <deque>
#include <optional>

#include "ros/msg_conversions.hpp"
#include "ros/nodes/lockstep.hpp"
#include "ros/nodes/node_config.hpp"
#include "ros/nodes/topics.hpp"
#include "runtime/sim_setup.hpp"

namespace dr = dronebee::ros;
using dronebee::bt::Nanoseconds;

namespace {

struct Inbox {
  std::deque<dronebee_msgs::ControlStep> steps;
  std::deque<dronebee_msgs::AttitudeCommand> commands;
  std::deque<double> gripper;
};

std::string crashOf(const dronebee::services::VehicleState& truth) {
  const double tilt = std::acos(std::clamp((truth.pose.orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
  if (truth.pose.position.z() < -0.2) return "crash: below the floor";
  if (tilt > 1.3) return "crash: tilted " + std::to_string(static_cast<int>(tilt * 57.3)) + " deg";
  return "";
}

int run() {
  ::ros::NodeHandle nh, pnh("~");
  const dr::NodeMission nm = dr::loadNodeMission(pnh);
  const auto& c = nm.config;
  auto clock = std::make_shared<dronebee::bt::SimClock>();
  dronebee::sim::Simulator sim(dronebee::runtime::simulatorConfigFor(c), c.seed, clock.get());
  const Nanoseconds period = dronebee::bt::fromSeconds(1.0 / c.control_hz);
  const auto intrinsics = sim.config().sensors.rgbd.color.intrinsics;

  auto pub_clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto pub_imu = nh.advertise<sensor_msgs::Imu>(dr::topics::kImu, 10000);
  auto pub_pose = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>(dr::topics::kSlamLikePose, 1000);
  auto pub_color = nh.advertise<sensor_msgs::Image>(dr::topics::kColor, 100);
  auto pub_depth = nh.advertise<sensor_msgs::Image>(dr::topics::kDepth, 100);
  auto pub_info = nh.advertise<sensor_msgs::CameraInfo>(dr::topics::kCameraInfo, 100);
  auto pub_feedback = nh.advertise<dronebee_msgs::GripperFeedback>(dr::topics::kGripperFeedback, 1000);
  auto pub_battery = nh.advertise<sensor_msgs::BatteryState>(dr::topics::kBattery, 1000);
  auto pub_truth = nh.advertise<geometry_msgs::PoseStamped>(dr::topics::kTruePose, 1000);
  auto pub_step = nh.advertise<dronebee_msgs::SimStep>(dr::topics::kSimStep, 1000);
  auto pub_sim_truth = nh.advertise<std_msgs::String>(dr::topics::kSimTruth, 1, /*latch=*/true);

  Inbox in;
  const auto hints = ::ros::TransportHints().tcpNoDelay();
  auto sub_step = nh.subscribe<dronebee_msgs::ControlStep>(
      dr::topics::kControlStep, 1000, [&](const dronebee_msgs::ControlStep::ConstPtr& m) { in.steps.push_back(*m); },
      ::ros::VoidConstPtr(), hints);
  auto sub_cmd = nh.subscribe<dronebee_msgs::AttitudeCommand>(
      dr::topics::kAttitudeCommand, 1000,
      [&](const dronebee_msgs::AttitudeCommand::ConstPtr& m) { in.commands.push_back(*m); }, ::ros::VoidConstPtr(),
      hints);
  auto sub_grip = nh.subscribe<std_msgs::Float64>(
      dr::topics::kGripperCommand, 1000, [&](const std_msgs::Float64::ConstPtr& m) { in.gripper.push_back(m->data); },
      ::ros::VoidConstPtr(), hints);

  // Every sensor topic must reach the mission before the first step, or the counts never match.
  const std::vector<::ros::Publisher*> sensors{&pub_imu, &pub_pose, &pub_color, &pub_depth, &pub_feedback,
                                               &pub_battery, &pub_step};
  auto connected = [&] {
    for (auto* p : sensors)
      if (p->getNumSubscribers() < 1) return false;
    return sub_step.getNumPublishers() >= 1 && sub_cmd.getNumPublishers() >= 1 && sub_grip.getNumPublishers() >= 1;
  };
  double connect_timeout = 60;
  pnh.getParam("connect_timeout", connect_timeout);
  if (!dr::spinUntil(connected, connect_timeout)) {
    ROS_ERROR("dronebee_sim: no dronebee_mission connected within %.0f s (wall)", connect_timeout);
    return 3;
  }
  ROS_INFO("dronebee_sim: mission connected; seed %llu, %s", static_cast<unsigned long long>(c.seed),
           c.world.c_str());

  std::string crash;
  auto publishPeriod = [&](Nanoseconds t) {
    dronebee_msgs::SimStep step;
    step.stamp = dr::toRosTime(t);
    for (const auto& s : sim.takeImu()) {
      pub_imu.publish(dr::toMsg(s));
      ++step.imu;
    }
    // Failure injection on the sensor link, as in SimMission (runtime/sim_setup.hpp).
    const auto faults = dronebee::runtime::linkFaultsAt(c, dronebee::bt::toSeconds(t));
    for (auto p : sim.takePoses()) {
      if (faults.drop_poses) continue;
      p.pose.position.x() += faults.pose_bias_x;
      pub_pose.publish(dr::toMsg(p));
      ++step.poses;
    }
    for (const auto& f : sim.takeGripperFeedback()) {
      pub_feedback.publish(dr::toMsg(f));
      ++step.gripper_feedback;
    }
    for (const auto& f : sim.takeRgbd()) {
      if (faults.drop_frames) continue;
      pub_color.publish(dr::toMsg(f.color));
      pub_depth.publish(dr::toMsg(f.depth));
      pub_info.publish(dr::toCameraInfo(intrinsics, f.color.stamp));
      ++step.rgbd;
    }
    pub_battery.publish(dr::toMsg(sim.battery()));
    step.battery = 1;
    const auto truth = sim.groundTruth();
    pub_truth.publish(dr::toPoseMsg(t, truth.pose));
    rosgraph_msgs::Clock clk;
    clk.clock = dr::toRosTime(t);
    pub_clock.publish(clk);
    step.crash = crash;
    pub_step.publish(step);
  };

  publishPeriod(clock->now());
  int rc = 0;
  while (::ros::ok()) {
    const Nanoseconds t = clock->now();
    // The mission's answer for this period: its ControlStep, the command stamped t, its gripper commands.
    auto answered = [&] {
      while (!in.steps.empty() && dr::fromRosTime(in.steps.front().stamp) < t) in.steps.pop_front();
      while (!in.commands.empty() && dr::fromRosTime(in.commands.front().header.stamp) < t) in.commands.pop_front();
      return !in.steps.empty() && dr::fromRosTime(in.steps.front().stamp) == t && !in.commands.empty() &&
             dr::fromRosTime(in.commands.front().header.stamp) == t && in.gripper.size() >= in.steps.front().gripper_commands;
    };
    if (!dr::spinUntil(answered, nm.step_timeout_s)) {
      if (!::ros::ok()) break;
      ROS_ERROR("dronebee_sim: no ControlStep/command for t = %.3f s within %.1f s (wall); stopping",
                dronebee::bt::toSeconds(t), nm.step_timeout_s);
      rc = 3;
      break;
    }
    const dronebee_msgs::ControlStep step = in.steps.front();
    in.steps.pop_front();
    const dronebee_msgs::AttitudeCommand cmd = in.commands.front();
    in.commands.pop_front();
    // Same order as SimMission: attitude command, gripper target, then arming.
    if (cmd.valid) sim.setCommand(dr::fromMsg(cmd));
    for (std::uint32_t i = 0; i < step.gripper_commands; ++i) {
      sim.setGripperTarget(in.gripper.front());
      in.gripper.pop_front();
    }
    sim.setArmed(cmd.armed);
    if (step.done || !crash.empty()) break;
    sim.step(period);
    crash = crashOf(sim.groundTruth());
    publishPeriod(clock->now());
  }

  int delivered = 0, dropped = 0, apples = 0;
  for (const auto& a : sim.apples()) {
    ++apples;
    delivered += a.status == dronebee::services::AppleStatus::kDelivered;
    dropped += a.status == dronebee::services::AppleStatus::kDropped;
  }
  std_msgs::String truth;
  truth.data = "{\"sim_time_s\":" + std::to_string(dronebee::bt::toSeconds(clock->now())) +
               ",\"apples_in_world\":" + std::to_string(apples) + ",\"delivered\":" + std::to_string(delivered) +
               ",\"dropped\":" + std::to_string(dropped) + ",\"crash\":\"" + crash + "\"}";
  pub_sim_truth.publish(truth);
  ROS_INFO("dronebee_sim: stopped at %.2f s simulated: %s", dronebee::bt::toSeconds(clock->now()), truth.data.c_str());
  // Let the latched truth reach its subscribers, and the mission end first (it publishes its
  // report after its last step): wait until its ControlStep publisher is gone, at most 5 s.
  dr::spinUntil([&] { return sub_step.getNumPublishers() == 0; }, 5.0);
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "dronebee_sim");
  try {
    return run();
  } catch (const std::exception& e) {
    ROS_FATAL("dronebee_sim: %s", e.what());
    return 2;
  }
}
