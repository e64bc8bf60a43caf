// dronebee_mission: the onboard MissionCore (EKF, perception + fruit map, flight controller,
// gripper judge, safety inputs, leaves, tree) on ROS topics. Parameters: the mission YAML and its
// overrides (see node_config.hpp).
// ~lockstep false (the default, the drone): free-running. One control period every 1/control_hz
// of ROS time (/clock when /use_sim_time is true, the wall clock otherwise), on the sensor
// messages that have arrived by then: every IMU sample, pose and gripper feedback, the newest
// complete RGB-D pair, the latest battery state. Stale or missing inputs are the EKF's and the
// tree's business (LocalizationHealthy), as in simulation. A period it falls behind by more than
// one period is skipped (counted). ROS time that stops moving for ~step_timeout wall seconds
// (the simulator's /clock is gone) ends the mission with exit 3.
// ~lockstep true (with dronebee_sim): one control period per SimStep, once that period's sensor
// messages are all in (their counts are in the SimStep), at the SimStep's time, answered with the
// AttitudeCommand, the gripper commands and a ControlStep: the same run as SimMission.
// The simulator's ground truth (dronebee_msgs/SimTruth, when a simulator publishes it) is the
// report's truth half, as in SimMission: grasp kinds, apples in the rig, delivered, dropped, energy.
// Publishes the estimated pose, odometry, detections, the fruit map (MarkerArray), the recorder
// topics (tree, status changes, ticks, blackboard, service calls), a last ControlStep with done
// and the latched mission report. Kill switch: std_msgs/Bool, latched.
#include <dronebee_msgs/ControlStep.h>
#include <dronebee_msgs/SimStep.h>
#include <dronebee_msgs/SimTruth.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <algorithm>

#include <chrono>
#include <deque>
#include <optional>
#include <sstream>

#include "ros/mission_recorder.hpp"
#include "ros/msg_conversions.hpp"
#include "ros/nodes/lockstep.hpp"
#include "ros/nodes/node_config.hpp"
#include "ros/nodes/topics.hpp"
#include "ros/nodes/truth_msg.hpp"
#include "ros/progress_report.hpp"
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
  std::deque<dronebee_msgs::SimTruth> truth;
  bool kill = false;
};

template <class M, class F>
::ros::Subscriber subscribe(::ros::NodeHandle& nh, const char* topic, std::uint32_t queue, F f) {
  return nh.subscribe<M>(
      topic, queue, [f](const typename M::ConstPtr& m) { f(*m); }, ::ros::VoidConstPtr(),
      ::ros::TransportHints().tcpNoDelay());
}

/// Free-running: the newest colour/depth pair with equal stamps (the two images travel on
/// separate connections); older images are dropped and counted, an unpaired newest one waits.
std::vector<dronebee::services::RgbdFrame> newestPair(Inbox& in, std::uint64_t& dropped) {
  std::vector<dronebee::services::RgbdFrame> frames;
  for (std::size_t i = in.color.size(); i-- > 0;) {
    const auto& stamp = in.color[i].header.stamp;
    for (std::size_t j = in.depth.size(); j-- > 0;) {
      if (in.depth[j].header.stamp != stamp) continue;
      dronebee::services::RgbdFrame f;
      f.color = dr::fromMsg(in.color[i]);
      f.depth = dr::depthFromMsg(in.depth[j]);
      frames.push_back(std::move(f));
      dropped += i + j;  // the older ones of both streams
      in.color.erase(in.color.begin(), in.color.begin() + static_cast<long>(i) + 1);
      in.depth.erase(in.depth.begin(), in.depth.begin() + static_cast<long>(j) + 1);
      return frames;
    }
  }
  return frames;
}

int run() {
  ::ros::NodeHandle nh, pnh("~");
  const dr::NodeMission nm = dr::loadNodeMission(pnh);
  const auto& c = nm.config;
  bool use_sim_time = false;
  ::ros::param::get("/use_sim_time", use_sim_time);
  if (nm.lockstep && !use_sim_time)
    ROS_WARN("dronebee_mission: /use_sim_time is not true; messages are stamped with the simulator's time anyway");

  auto clock = std::make_shared<dronebee::bt::SimClock>();
  rt::MissionCore core(c, rt::onboardGeometryFromFiles(c.vehicle, c.sensors), clock, nm.tree_override);
  core.recordDetections(true);

  dr::RecorderOptions ro;
  ro.publish = true;
  pnh.getParam("bag", ro.bag_path);  // also write the recorder's bag (empty: topics only)
  dr::MissionRecorder recorder(core.tree(), ro);
  core.setServiceCallLogger(&recorder);
  dr::ProgressReport progress(recorder, core);  // the report so far, once a second: a killed node keeps it

  auto pub_cmd = nh.advertise<dronebee_msgs::AttitudeCommand>(dr::topics::kAttitudeCommand, 1000);
  auto pub_grip = nh.advertise<std_msgs::Float64>(dr::topics::kGripperCommand, 1000);
  auto pub_step = nh.advertise<dronebee_msgs::ControlStep>(dr::topics::kControlStep, 1000);
  // Estimated pose, odometry, detections, fruit map and report go through the recorder: published
  // from its thread (never slowing the loop) and written to the bag when there is one.

  Inbox in;
  auto s1 =
      subscribe<dronebee_msgs::SimStep>(nh, dr::topics::kSimStep, 1000, [&](const auto& m) { in.steps.push_back(m); });
  auto s2 = subscribe<sensor_msgs::Imu>(nh, dr::topics::kImu, 10000, [&](const auto& m) { in.imu.push_back(m); });
  auto s3 = subscribe<geometry_msgs::PoseWithCovarianceStamped>(nh, dr::topics::kSlamLikePose, 1000,
                                                                [&](const auto& m) { in.poses.push_back(m); });
  auto s4 = subscribe<dronebee_msgs::GripperFeedback>(nh, dr::topics::kGripperFeedback, 1000,
                                                      [&](const auto& m) { in.feedback.push_back(m); });
  auto s5 = subscribe<sensor_msgs::Image>(nh, dr::topics::kColor, 100, [&](const auto& m) { in.color.push_back(m); });
  auto s6 = subscribe<sensor_msgs::Image>(nh, dr::topics::kDepth, 100, [&](const auto& m) { in.depth.push_back(m); });
  auto s7 = subscribe<sensor_msgs::BatteryState>(nh, dr::topics::kBattery, 1000,
                                                 [&](const auto& m) { in.battery.push_back(m); });
  auto s8 =
      subscribe<std_msgs::Bool>(nh, dr::topics::kKillSwitch, 10, [&](const auto& m) { in.kill = in.kill || m.data; });
  auto s9 = subscribe<dronebee_msgs::SimTruth>(nh, dr::topics::kSimPeriodTruth, 1000,
                                               [&](const auto& m) { in.truth.push_back(m); });

  double connect_timeout = 60;
  pnh.getParam("connect_timeout", connect_timeout);
  if (nm.lockstep) {
    // The simulator must hear our first answer: wait until it subscribed to all three.
    auto connected = [&] {
      return pub_cmd.getNumSubscribers() >= 1 && pub_grip.getNumSubscribers() >= 1 && pub_step.getNumSubscribers() >= 1;
    };
    if (!dr::spinUntil(connected, connect_timeout)) {
      ROS_ERROR("dronebee_mission: no dronebee_sim connected within %.0f s (wall)", connect_timeout);
      return 3;
    }
    ROS_INFO("dronebee_mission: simulator connected, lockstep; tree %s", core.tree().mainTreeId().c_str());
  } else {
    // With /use_sim_time, ROS time is 0 until the first /clock.
    if (!dr::spinUntil([] { return ::ros::Time::isValid() && !::ros::Time::now().isZero(); }, connect_timeout)) {
      ROS_ERROR(
          "dronebee_mission: no ROS time within %.0f s (wall): /use_sim_time is true and nothing publishes /clock",
          connect_timeout);
      return 3;
    }
    ROS_INFO("dronebee_mission: free-running on %s time from %.3f s; tree %s", use_sim_time ? "/clock" : "wall",
             ::ros::Time::now().toSec(), core.tree().mainTreeId().c_str());
  }

  const auto wall0 = std::chrono::steady_clock::now();
  double map_period_s = 0.5;
  pnh.getParam("fruit_map_period", map_period_s);
  Nanoseconds next_map = 0;
  rt::MissionTruthLog truth;  // the simulator's, when one publishes it; never fed to the core
  std::string outcome;
  int rc = 0;

  // One control period at time t, once its inputs are in the core; publishes the commands.
  // Returns the period's ControlStep (done set when the mission is over).
  auto controlAt = [&](const ::ros::Time& stamp) {
    const Nanoseconds t = dr::fromRosTime(stamp);
    clock->set(t);
    core.setKillSwitch(in.kill);
    const rt::ControlOutput out = core.control();
    // What the jaw really holds when Grasp finishes, noted beside the core as SimMission does.
    if (core.events().graspJustFinished() && !truth.empty()) truth.graspFinished(dronebee::bt::toSeconds(t));

    dronebee_msgs::ControlStep step;
    step.stamp = stamp;
    step.tree_status = static_cast<std::uint8_t>(out.status);
    auto cmd = dr::toMsg(out.command, out.command_valid, out.armed);
    cmd.header.stamp = stamp;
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
    progress.update(t);
    if (!truth.empty() && !truth.latest().crash.empty())
      outcome = truth.latest().crash;
    else if (out.status == dronebee::bt::NodeStatus::SUCCESS || out.status == dronebee::bt::NodeStatus::FAILURE)
      outcome = std::string(dronebee::bt::toString(out.status));
    else if (dronebee::bt::toSeconds(t) >= c.time_limit_s)
      outcome = "time limit";
    step.done = !outcome.empty();
    return step;
  };

  bool first_step = true;
  while (::ros::ok() && nm.lockstep) {
    // Everything the simulator sent for this period: the SimStep and the messages it counts.
    auto complete = [&] {
      if (in.steps.empty()) return false;
      const auto& s = in.steps.front();
      return in.imu.size() >= s.imu && in.poses.size() >= s.poses && in.feedback.size() >= s.gripper_feedback &&
             in.color.size() >= s.rgbd && in.depth.size() >= s.rgbd && in.battery.size() >= s.battery &&
             in.truth.size() >= s.truth;
    };
    // The first step also carries the simulator's start-up (world, textures, first frames),
    // which on a loaded machine (CI running tests side by side) took longer than step_timeout:
    // it gets the connection's allowance instead.
    const double step_timeout = first_step ? std::max(nm.step_timeout_s, connect_timeout) : nm.step_timeout_s;
    if (!dr::spinUntil(complete, step_timeout)) {
      if (!::ros::ok()) break;
      ROS_ERROR(
          "dronebee_mission: no complete SimStep after t = %.3f s within %.1f s (wall) "
          "(is dronebee_sim in lockstep too? ~lockstep)",
          dronebee::bt::toSeconds(clock->now()), step_timeout);
      outcome = "simulator lost";
      rc = 3;
      break;
    }
    first_step = false;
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
    for (std::uint32_t i = 0; i < s.battery; ++i, in.battery.pop_front())
      core.setBattery(dr::fromMsg(in.battery.front()));
    for (std::uint32_t i = 0; i < s.truth; ++i, in.truth.pop_front()) truth.observe(dr::fromMsg(in.truth.front()));

    dronebee_msgs::ControlStep step = controlAt(s.stamp);
    if (!s.crash.empty()) {
      outcome = s.crash;
      step.done = true;
    }
    pub_step.publish(step);
    if (step.done) break;
  }

  const ::ros::Duration period(1.0 / c.control_hz);
  const ::ros::Duration kImuWait(0.1);  // half the controller's max_state_age (0.2 s)
  ::ros::Time next = ::ros::Time::now(), last;
  std::uint64_t periods = 0, skipped = 0, frames_dropped = 0, imu_silent = 0;
  while (::ros::ok() && !nm.lockstep) {
    // Due at `next`, once a new IMU sample is in too (on a busy machine delivery trails /clock,
    // and without a new state the control law has nothing to act on: the autopilot holds the
    // last command); an IMU silent for kImuWait runs the period on ROS time, so the estimate ages.
    auto fresh_imu = [&] { return !in.imu.empty() && in.imu.back().header.stamp > last; };
    auto due = [&] {
      const ::ros::Time t = ::ros::Time::now();
      return t >= next && (fresh_imu() || t >= next + kImuWait);
    };
    if (!dr::spinUntil(due, nm.step_timeout_s)) {
      if (!::ros::ok()) break;
      ROS_ERROR("dronebee_mission: ROS time stopped at %.3f s for %.1f s (wall): the simulator's /clock is gone",
                ::ros::Time::now().toSec(), nm.step_timeout_s);
      outcome = "clock lost";
      rc = 3;
      break;
    }
    // Late, spinUntil returned at once: take in what arrived meanwhile, or the inputs go stale.
    ::ros::getGlobalCallbackQueue()->callAvailable(::ros::WallDuration(0));
    ::ros::Time now = ::ros::Time::now();
    // The period runs at the newest IMU sample's time when one came in (delivery may lag ROS
    // time on a busy machine), at ROS time otherwise (a silent IMU must age the estimate). That
    // keeps the clock and the estimate's stamp together as in simulation, which control/ relies
    // on: SetpointMonitor::reached() with hold_time 0 judges only tracking records stamped >= now
    // and, finding none when the newest is older than now, says "reached" (on ROS time alone
    // Retreat, Deliver and ReturnToHover ended at once and the apple fell beside the basket).
    if (!fresh_imu())
      ++imu_silent;
    else if ((in.imu.back().header.stamp - now) < period)
      now = in.imu.back().header.stamp;
    // else: the sample is ahead of /clock (its update trails): ROS time, behind the state's stamp
    if (now <= last) now = last + ::ros::Duration(0, 1);  // the core's clock never goes back
    last = now;
    for (; !in.imu.empty(); in.imu.pop_front()) core.addImu(dr::fromMsg(in.imu.front()));
    for (; !in.poses.empty(); in.poses.pop_front()) core.addPose(dr::fromMsg(in.poses.front()));
    for (; !in.feedback.empty(); in.feedback.pop_front()) core.addGripperFeedback(dr::fromMsg(in.feedback.front()));
    core.addRgbd(newestPair(in, frames_dropped));
    if (!in.battery.empty()) core.setBattery(dr::fromMsg(in.battery.back()));
    in.battery.clear();
    if (!in.truth.empty()) truth.observe(dr::fromMsg(in.truth.back()));
    in.truth.clear();
    in.steps.clear();  // a lockstep simulator's, ignored

    const dronebee_msgs::ControlStep step = controlAt(now);
    ++periods;
    if (step.done) {
      pub_step.publish(step);  // a free-running simulator stops on it
      break;
    }
    next += period;
    if (now - next > period) {  // fell behind: start again from now rather than catch up
      skipped += static_cast<std::uint64_t>((now - next).toSec() / period.toSec());
      next = now + period;
    }
  }
  if (!nm.lockstep)
    ROS_INFO(
        "dronebee_mission: free-running: %llu control periods, %llu skipped (late), %llu on ROS time (no new "
        "IMU sample), %llu images dropped (stale)",
        static_cast<unsigned long long>(periods), static_cast<unsigned long long>(skipped),
        static_cast<unsigned long long>(imu_silent), static_cast<unsigned long long>(frames_dropped));
  core.halt();
  const rt::TruthReport truth_report = truth.report();
  const rt::MissionReport report = rt::assembleReport(
      core.onboardReport(outcome.empty() ? "interrupted" : outcome), truth.empty() ? nullptr : &truth_report,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  std::ostringstream summary;
  report.print(summary);
  recorder.logReport(clock->now(), report.outcome, summary.str(), report.toJson());
  core.setServiceCallLogger(nullptr);
  recorder.close();
  const auto rs = recorder.stats();
  ROS_INFO_STREAM(
      "dronebee_mission: " << summary.str()
                           << (!truth.empty() ? "" : "(no simulator truth: grasp kinds and the rig unknown)\n")
                           << "recorder: " << rs.written << " records, " << rs.dropped << " dropped"
                           << (rs.error.empty() ? "" : ", error: " + rs.error));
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
