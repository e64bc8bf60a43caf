#include "runtime/sim_mission.hpp"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <thread>

#include "runtime/mission_core.hpp"
#include "runtime/sim_setup.hpp"
#include "runtime/sim_truth.hpp"
#include "sim/simulator.hpp"

namespace dronebee::runtime {

struct SimMission::Impl {
  Impl(const MissionConfig& c, const RunOptions& o)
      : clock(std::make_shared<bt::SimClock>()),
        simulator(simulatorConfigFor(c), c.seed, clock.get()),
        core(c, onboardGeometry(simulator.config().vehicle, simulator.config().sensors), clock, o.tree_override, o.main_tree) {}

  std::shared_ptr<bt::SimClock> clock;
  sim::Simulator simulator;
  MissionCore core;
  double energy_j = 0;
  std::string crash;
};

SimMission::SimMission(const MissionConfig& config, const RunOptions& options)
    : config_(config), options_(options), impl_(std::make_unique<Impl>(config, options)) {}

SimMission::~SimMission() = default;

bt::Tree& SimMission::tree() { return impl_->core.tree(); }
sim::Simulator& SimMission::simulator() { return impl_->simulator; }
const services::FruitMap& SimMission::fruitMap() const { return impl_->core.fruitMap(); }
void SimMission::setServiceCallLogger(services::ServiceCallLogger* logger) { impl_->core.setServiceCallLogger(logger); }
MissionCore& SimMission::core() { return impl_->core; }

bt::NodeStatus SimMission::step() {
  Impl& m = *impl_;
  MissionCore& core = m.core;
  core.setBattery(m.simulator.battery());
  const ControlOutput out = core.control();
  // Same order as the drone's link: attitude command, gripper target, then arming (arming resets
  // the emulated autopilot).
  if (out.command_valid) m.simulator.setCommand(out.command);
  if (out.gripper_target) m.simulator.setGripperTarget(*out.gripper_target);
  if (core.events().graspJustFinished()) {
    const auto g = m.simulator.gripper();
    core.events().setGraspTruth(graspName(g.grasp), g.apple_id, describeMiss(m.simulator));
  }
  m.simulator.setArmed(out.armed);

  const bt::Nanoseconds period = core.controlPeriod();
  m.simulator.step(period);

  for (const auto& s : m.simulator.takeImu()) core.addImu(s);
  const double now_s = bt::toSeconds(m.clock->now());
  // Failure injection on the sensor link (SLAM lost or drifting, camera link down).
  const LinkFaults faults = linkFaultsAt(config_, now_s);
  for (auto p : m.simulator.takePoses()) {
    if (faults.drop_poses) continue;
    p.pose.position.x() += faults.pose_bias_x;
    core.addPose(p);
  }
  for (const auto& f : m.simulator.takeGripperFeedback()) core.addGripperFeedback(f);
  auto frames = m.simulator.takeRgbd();  // rendered either way: the simulator's state stays the same
  if (!faults.drop_frames) core.addRgbd(std::move(frames));
  const auto b = m.simulator.battery();
  m.energy_j += b.voltage * b.current * bt::toSeconds(period);

  if (std::string c = crashCause(m.simulator.groundTruth()); !c.empty()) m.crash = c;  // latest cause wins
  return out.status;
}

MissionReport SimMission::run() {
  Impl& m = *impl_;
  const auto wall0 = std::chrono::steady_clock::now();
  const double limit = config_.time_limit_s;
  double next_progress = 0;
  double next_telemetry = 0;
  const double soc0 = m.simulator.battery().state_of_charge;
  std::string outcome;
  while (true) {
    const bt::NodeStatus s = step();
    const double t = bt::toSeconds(m.clock->now());
    if (options_.on_progress && t >= next_progress) {
      MissionProgress p;
      p.sim_time_s = t;
      p.active_leaf = m.core.events().activeLeaf();
      for (const auto& a : m.simulator.apples()) p.delivered += a.status == services::AppleStatus::kDelivered;
      p.battery_soc = m.simulator.battery().state_of_charge;
      p.position = m.simulator.groundTruth().pose.position;
      options_.on_progress(p);
      next_progress += options_.progress_period_s;
    }
    if (options_.on_telemetry && t >= next_telemetry) {
      MissionTelemetry tm;
      tm.sim_time_s = t;
      tm.position_truth = m.simulator.groundTruth().pose.position;
      tm.position_estimate = m.core.estimate().state.pose.position;
      const auto b = m.simulator.battery();
      tm.battery_soc = b.state_of_charge;
      tm.battery_voltage = b.voltage;
      tm.thrust_percent = m.core.lastCommand().thrust_percent;
      tm.truth = m.simulator.groundTruth();
      tm.estimate = m.core.estimate();
      tm.command = m.core.lastCommand();
      tm.battery = b;
      tm.active_leaf = m.core.events().activeLeaf();
      options_.on_telemetry(tm);
      next_telemetry += options_.telemetry_period_s;
    }
    if (options_.realtime)
      std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds(m.clock->now()));
    if (s == bt::NodeStatus::SUCCESS || s == bt::NodeStatus::FAILURE) {
      outcome = std::string(bt::toString(s));
      break;
    }
    if (!m.crash.empty()) {
      outcome = m.crash;
      break;
    }
    if (t >= limit) {
      outcome = "time limit";
      break;
    }
  }
  m.core.halt();

  MissionReport r = m.core.report(outcome);
  // The simulator's truth replaces what the onboard stack could only believe.
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.energy_wh = m.energy_j / 3600.0;
  r.battery_start = soc0;
  r.battery_end = m.simulator.battery().state_of_charge;
  r.delivered = 0;
  for (const auto& a : m.simulator.apples()) {
    ++r.apples_in_world;
    r.delivered += a.status == services::AppleStatus::kDelivered;
    r.dropped += a.status == services::AppleStatus::kDropped;
  }
  return r;
}

}  // namespace dronebee::runtime
