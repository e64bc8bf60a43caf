// dronebee_sim: the embedded simulator speaking ROS. Publishes /clock (sim time), the IMU, the
// SLAM-like pose sensor, RGB-D (colour, registered depth, camera info), gripper feedback, battery,
// the ground-truth pose and, every period, the ground truth the mission's report needs
// (dronebee_msgs/SimTruth); takes the attitude/thrust command, arming and the gripper command.
// ~lockstep true: after each control period it publishes the period's sensor messages and a
// SimStep saying how many; it steps again only once the mission's ControlStep for that time (and
// its commands) are in. Same config, seed and commands: same run. ~lockstep false (free-running,
// the default): it steps at ~rate simulated seconds per wall second (1 = real time, 0 = as fast
// as it can) without waiting for anyone, holding the last command it received, as a vehicle
// would; it stops on the mission's done ControlStep, a crash, or 5 s of sim time past the time
// limit. Either way it first waits for a mission to connect (~connect_timeout), and it never
// hangs: no answer within ~step_timeout wall seconds (lockstep) and it says so and exits 3.
#include <dronebee_msgs/AttitudeCommand.h>
#include <dronebee_msgs/ControlStep.h>
#include <dronebee_msgs/SimStep.h>
#include <dronebee_msgs/SimTruth.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>

#include "ros/msg_conversions.hpp"
#include "ros/nodes/lockstep.hpp"
#include "ros/nodes/node_config.hpp"
#include "ros/nodes/topics.hpp"
#include "ros/nodes/truth_msg.hpp"
#include "runtime/sim/sim_side.hpp"
#include "sim/simulator.hpp"

namespace dr = dronebee::ros;
using dronebee::bt::Nanoseconds;

namespace {

struct Inbox {
  std::deque<dronebee_msgs::ControlStep> steps;
  std::deque<dronebee_msgs::AttitudeCommand> commands;
  std::deque<double> gripper;
  bool done = false;  // a ControlStep with done arrived (free-running)
};

/// Processes callbacks until the wall clock reaches `until` (free-running pace).
void spinUntilWall(const ::ros::WallTime& until) {
  while (::ros::ok()) {
    const ::ros::WallTime now = ::ros::WallTime::now();
    if (now >= until) return;
    const ::ros::WallDuration left = until - now;
    ::ros::getGlobalCallbackQueue()->callAvailable(std::min(left, ::ros::WallDuration(0.002)));
  }
}

int run() {
  ::ros::NodeHandle nh, pnh("~");
  const dr::NodeMission nm = dr::loadNodeMission(pnh);
  const auto& c = nm.config;
  auto clock = std::make_shared<dronebee::bt::SimClock>();
  dronebee::runtime::SimSide side(c, *clock);  // the same simulator half as SimMission's
  const Nanoseconds period = dronebee::bt::fromSeconds(1.0 / c.control_hz);
  const auto intrinsics = side.simulator().config().sensors.rgbd.color.intrinsics;

  auto pub_clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto pub_imu = nh.advertise<sensor_msgs::Imu>(dr::topics::kImu, 10000);
  auto pub_pose = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>(dr::topics::kSlamLikePose, 1000);
  auto pub_color = nh.advertise<sensor_msgs::Image>(dr::topics::kColor, 100);
  auto pub_depth = nh.advertise<sensor_msgs::Image>(dr::topics::kDepth, 100);
  auto pub_info = nh.advertise<sensor_msgs::CameraInfo>(dr::topics::kCameraInfo, 100);
  auto pub_feedback = nh.advertise<dronebee_msgs::GripperFeedback>(dr::topics::kGripperFeedback, 1000);
  auto pub_battery = nh.advertise<sensor_msgs::BatteryState>(dr::topics::kBattery, 1000);
  auto pub_truth = nh.advertise<geometry_msgs::PoseStamped>(dr::topics::kTruePose, 1000);
  auto pub_period_truth = nh.advertise<dronebee_msgs::SimTruth>(dr::topics::kSimPeriodTruth, 1000);
  auto pub_step = nh.advertise<dronebee_msgs::SimStep>(dr::topics::kSimStep, 1000);
  auto pub_sim_truth = nh.advertise<std_msgs::String>(dr::topics::kSimTruth, 1, /*latch=*/true);

  Inbox in;
  const auto hints = ::ros::TransportHints().tcpNoDelay();
  auto sub_step = nh.subscribe<dronebee_msgs::ControlStep>(
      dr::topics::kControlStep, 1000,
      [&](const dronebee_msgs::ControlStep::ConstPtr& m) {
        in.steps.push_back(*m);
        in.done = in.done || m->done;
      },
      ::ros::VoidConstPtr(), hints);
  auto sub_cmd = nh.subscribe<dronebee_msgs::AttitudeCommand>(
      dr::topics::kAttitudeCommand, 1000,
      [&](const dronebee_msgs::AttitudeCommand::ConstPtr& m) { in.commands.push_back(*m); }, ::ros::VoidConstPtr(),
      hints);
  auto sub_grip = nh.subscribe<std_msgs::Float64>(
      dr::topics::kGripperCommand, 1000, [&](const std_msgs::Float64::ConstPtr& m) { in.gripper.push_back(m->data); },
      ::ros::VoidConstPtr(), hints);

  // Lockstep: every sensor topic must reach the mission before the first step, or the counts
  // never match. Free-running: the mission's first seconds are not lost either.
  std::vector<::ros::Publisher*> sensors{&pub_imu, &pub_pose, &pub_color, &pub_depth, &pub_feedback, &pub_battery};
  if (nm.lockstep) sensors.push_back(&pub_step);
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
  ROS_INFO("dronebee_sim: mission connected; seed %llu, %s, %s", static_cast<unsigned long long>(c.seed),
           c.world.c_str(), nm.lockstep ? "lockstep" : ("free-running at rate " + std::to_string(nm.rate)).c_str());

  auto publishPeriod = [&](Nanoseconds t) {
    dronebee_msgs::SimStep step;
    step.stamp = dr::toRosTime(t);
    const dronebee::runtime::SensorBatch batch = side.takeSensors();  // link faults applied
    for (const auto& s : batch.imu) pub_imu.publish(dr::toMsg(s));
    for (const auto& p : batch.poses) pub_pose.publish(dr::toMsg(p));
    for (const auto& f : batch.gripper_feedback) pub_feedback.publish(dr::toMsg(f));
    for (const auto& f : batch.rgbd) {
      pub_color.publish(dr::toMsg(f.color));
      pub_depth.publish(dr::toMsg(f.depth));
      pub_info.publish(dr::toCameraInfo(intrinsics, f.color.stamp));
    }
    step.imu = static_cast<std::uint32_t>(batch.imu.size());
    step.poses = static_cast<std::uint32_t>(batch.poses.size());
    step.gripper_feedback = static_cast<std::uint32_t>(batch.gripper_feedback.size());
    step.rgbd = static_cast<std::uint32_t>(batch.rgbd.size());
    pub_battery.publish(dr::toMsg(batch.battery));
    step.battery = 1;
    pub_period_truth.publish(dr::toMsg(side.truth()));
    step.truth = 1;
    pub_truth.publish(dr::toPoseMsg(t, side.simulator().groundTruth().pose));
    rosgraph_msgs::Clock clk;
    clk.clock = dr::toRosTime(t);
    pub_clock.publish(clk);
    step.crash = side.crash();
    if (nm.lockstep) pub_step.publish(step);
  };
  auto apply = [&](const dronebee_msgs::AttitudeCommand& cmd, std::uint32_t gripper_commands) {
    dronebee::runtime::ControlOutput out;
    out.command_valid = cmd.valid;
    out.command = dr::fromMsg(cmd);
    out.armed = cmd.armed;
    // Only the last target of a period reaches the actuator (MissionCore sends one at most).
    for (std::uint32_t i = 0; i < gripper_commands && !in.gripper.empty(); ++i) {
      out.gripper_target = in.gripper.front();
      in.gripper.pop_front();
    }
    side.apply(out);
  };
  auto advance = [&] {
    side.step(period);
    publishPeriod(clock->now());
  };

  publishPeriod(clock->now());
  int rc = 0;
  const ::ros::WallTime wall0 = ::ros::WallTime::now();
  std::uint64_t commands_applied = 0;
  while (::ros::ok() && nm.lockstep) {
    const Nanoseconds t = clock->now();
    // The mission's answer for this period: its ControlStep, the command stamped t, its gripper commands.
    auto answered = [&] {
      while (!in.steps.empty() && dr::fromRosTime(in.steps.front().stamp) < t) in.steps.pop_front();
      while (!in.commands.empty() && dr::fromRosTime(in.commands.front().header.stamp) < t) in.commands.pop_front();
      return !in.steps.empty() && dr::fromRosTime(in.steps.front().stamp) == t && !in.commands.empty() &&
             dr::fromRosTime(in.commands.front().header.stamp) == t &&
             in.gripper.size() >= in.steps.front().gripper_commands;
    };
    if (!dr::spinUntil(answered, nm.step_timeout_s)) {
      if (!::ros::ok()) break;
      ROS_ERROR(
          "dronebee_sim: no ControlStep/command for t = %.3f s within %.1f s (wall); stopping "
          "(is dronebee_mission in lockstep too? ~lockstep)",
          dronebee::bt::toSeconds(t), nm.step_timeout_s);
      rc = 3;
      break;
    }
    const dronebee_msgs::ControlStep step = in.steps.front();
    in.steps.pop_front();
    apply(in.commands.front(), step.gripper_commands);
    in.commands.pop_front();
    ++commands_applied;
    if (step.done || !side.crash().empty()) break;
    advance();
  }
  while (::ros::ok() && !nm.lockstep) {
    // Whatever the mission sent by now, in the order it came; the autopilot holds the last one.
    ::ros::getGlobalCallbackQueue()->callAvailable(::ros::WallDuration(0));
    for (; !in.commands.empty(); in.commands.pop_front(), ++commands_applied) apply(in.commands.front(), 0);
    for (; !in.gripper.empty(); in.gripper.pop_front()) side.setGripperTarget(in.gripper.front());
    if (in.done || !side.crash().empty()) break;
    if (dronebee::bt::toSeconds(clock->now()) > c.time_limit_s + 5.0) {
      ROS_ERROR("dronebee_sim: %.1f s simulated, past the time limit, and no mission said done; stopping",
                dronebee::bt::toSeconds(clock->now()));
      rc = 3;
      break;
    }
    advance();
    if (nm.rate > 0) spinUntilWall(wall0 + ::ros::WallDuration(dronebee::bt::toSeconds(clock->now()) / nm.rate));
  }
  const double wall_s = (::ros::WallTime::now() - wall0).toSec();

  const dronebee::runtime::PeriodTruth end = side.truth();
  int delivered = 0, dropped = 0;
  for (const auto& a : end.apples) {
    delivered += a.status == dronebee::services::AppleStatus::kDelivered;
    dropped += a.status == dronebee::services::AppleStatus::kDropped;
  }
  std_msgs::String truth;
  truth.data = "{\"sim_time_s\":" + std::to_string(dronebee::bt::toSeconds(clock->now())) +
               ",\"apples_in_world\":" + std::to_string(end.apples.size()) +
               ",\"delivered\":" + std::to_string(delivered) + ",\"dropped\":" + std::to_string(dropped) +
               ",\"energy_wh\":" + std::to_string(end.energy_wh) + ",\"crash\":\"" + end.crash + "\"}";
  pub_sim_truth.publish(truth);
  ROS_INFO("dronebee_sim: stopped at %.2f s simulated after %.2f s wall, %llu commands applied: %s",
           dronebee::bt::toSeconds(clock->now()), wall_s, static_cast<unsigned long long>(commands_applied),
           truth.data.c_str());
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
