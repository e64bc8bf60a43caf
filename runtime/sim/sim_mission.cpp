#include "runtime/sim/sim_mission.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "runtime/mission_core.hpp"
#include "runtime/sim/sim_setup.hpp"
#include "runtime/sim/sim_side.hpp"
#include "sim/simulator.hpp"

namespace dronebee::runtime {

struct SimMission::Impl {
  Impl(const MissionConfig& c, const RunOptions& o)
      : clock(std::make_shared<bt::SimClock>()),
        side(c, *clock),
        core(c, onboardGeometry(side.simulator().config().vehicle, side.simulator().config().sensors), clock,
             o.tree_override, o.main_tree) {}

  std::shared_ptr<bt::SimClock> clock;
  SimSide side;
  MissionCore core;
  MissionTruthLog truth;
};

SimMission::SimMission(const MissionConfig& config, const RunOptions& options)
    : config_(config), options_(options), impl_(std::make_unique<Impl>(config, options)) {
  impl_->truth.observe(impl_->side.truth());  // the start: where the apples hang, the charge
}

SimMission::~SimMission() = default;

bt::Tree& SimMission::tree() {
  return impl_->core.tree();
}
sim::Simulator& SimMission::simulator() {
  return impl_->side.simulator();
}
const services::FruitMap& SimMission::fruitMap() const {
  return impl_->core.fruitMap();
}
void SimMission::setServiceCallLogger(services::ServiceCallLogger* logger) {
  impl_->core.setServiceCallLogger(logger);
}
MissionCore& SimMission::core() {
  return impl_->core;
}

bt::NodeStatus SimMission::step() {
  Impl& m = *impl_;
  MissionCore& core = m.core;
  core.setBattery(m.side.battery());
  const ControlOutput out = core.control();
  m.side.apply(out);
  // The composition, which owns both halves, notes what the jaw really holds when the tree's
  // Grasp finishes; the core never sees it.
  if (core.events().graspJustFinished()) m.truth.graspFinished(bt::toSeconds(m.clock->now()));

  m.side.step(core.controlPeriod());
  SensorBatch batch = m.side.takeSensors();
  for (const auto& s : batch.imu) core.addImu(s);
  for (const auto& p : batch.poses) core.addPose(p);
  for (const auto& f : batch.gripper_feedback) core.addGripperFeedback(f);
  core.addRgbd(batch.rgbd);
  m.truth.observe(m.side.truth());
  return out.status;
}

MissionReport SimMission::run() {
  Impl& m = *impl_;
  const auto wall0 = std::chrono::steady_clock::now();
  const double limit = config_.time_limit_s;
  double next_progress = 0;
  double next_telemetry = 0;
  std::string outcome;
  while (true) {
    const bt::NodeStatus s = step();
    const double t = bt::toSeconds(m.clock->now());
    const sim::Simulator& simulator = m.side.simulator();
    if (options_.on_progress && t >= next_progress) {
      MissionProgress p;
      p.sim_time_s = t;
      p.active_leaf = m.core.events().activeLeaf();
      for (const auto& a : m.truth.latest().apples) p.delivered += a.status == services::AppleStatus::kDelivered;
      p.battery_soc = m.side.battery().state_of_charge;
      p.position = simulator.groundTruth().pose.position;
      options_.on_progress(p);
      next_progress += options_.progress_period_s;
    }
    if (options_.on_telemetry && t >= next_telemetry) {
      MissionTelemetry tm;
      tm.sim_time_s = t;
      tm.position_truth = simulator.groundTruth().pose.position;
      tm.position_estimate = m.core.estimate().state.pose.position;
      const auto b = m.side.battery();
      tm.battery_soc = b.state_of_charge;
      tm.battery_voltage = b.voltage;
      tm.thrust_percent = m.core.lastCommand().thrust_percent;
      tm.truth = simulator.groundTruth();
      tm.estimate = m.core.estimate();
      tm.command = m.core.lastCommand();
      tm.battery = b;
      tm.active_leaf = m.core.events().activeLeaf();
      options_.on_telemetry(tm);
      next_telemetry += options_.telemetry_period_s;
    }
    if (options_.realtime) std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds(m.clock->now()));
    if (s == bt::NodeStatus::SUCCESS || s == bt::NodeStatus::FAILURE) {
      outcome = std::string(bt::toString(s));
      break;
    }
    if (!m.side.crash().empty()) break;  // the report says which crash
    if (t >= limit) {
      outcome = "time limit";
      break;
    }
  }
  m.core.halt();
  const TruthReport truth = m.truth.report();
  return assembleReport(m.core.onboardReport(outcome), &truth,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
}

}  // namespace dronebee::runtime
