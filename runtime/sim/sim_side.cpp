#include "runtime/sim/sim_side.hpp"

#include "runtime/sim/sim_setup.hpp"
#include "runtime/sim/sim_truth.hpp"
#include "sim/simulator.hpp"

namespace dronebee::runtime {

SimSide::SimSide(const MissionConfig& config, bt::SimClock& clock)
    : config_(config),
      clock_(clock),
      simulator_(std::make_unique<sim::Simulator>(simulatorConfigFor(config), config.seed, &clock)),
      soc0_(simulator_->battery().state_of_charge) {}

SimSide::~SimSide() = default;

void SimSide::apply(const ControlOutput& c) {
  if (c.command_valid) simulator_->setCommand(c.command);
  if (c.gripper_target) simulator_->setGripperTarget(*c.gripper_target);
  simulator_->setArmed(c.armed);
}

void SimSide::setGripperTarget(double stroke) {
  simulator_->setGripperTarget(stroke);
}

void SimSide::step(bt::Nanoseconds period) {
  simulator_->step(period);
  energy_.add(simulator_->battery(), bt::toSeconds(period));
  if (crash_.empty()) crash_ = crashCause(simulator_->groundTruth());
}

SensorBatch SimSide::takeSensors() {
  SensorBatch b;
  b.imu = simulator_->takeImu();
  const LinkFaults faults = linkFaultsAt(config_, bt::toSeconds(clock_.now()));
  for (auto p : simulator_->takePoses()) {
    if (faults.drop_poses) continue;
    p.pose.position.x() += faults.pose_bias_x;
    b.poses.push_back(p);
  }
  b.gripper_feedback = simulator_->takeGripperFeedback();
  auto frames = simulator_->takeRgbd();  // rendered either way: the simulator's state stays the same
  if (!faults.drop_frames)
    for (auto& f : frames) b.rgbd.push_back(std::move(static_cast<services::RgbdFrame&>(f)));  // no labels onboard
  b.battery = simulator_->battery();
  return b;
}

services::BatteryState SimSide::battery() const {
  return simulator_->battery();
}

PeriodTruth SimSide::truth() const {
  PeriodTruth t;
  t.stamp = clock_.now();
  const auto g = simulator_->gripper();
  t.grasp = graspName(g.grasp);
  t.grasp_apple = g.apple_id;
  t.miss = describeMiss(*simulator_);
  for (const auto& a : simulator_->apples()) {
    if (static_cast<std::size_t>(a.id) >= t.apples.size()) t.apples.resize(static_cast<std::size_t>(a.id) + 1);
    t.apples[static_cast<std::size_t>(a.id)] = AppleState{a.status, a.center};
  }
  t.energy_wh = energy_.wattHours();
  t.battery_start = soc0_;
  t.battery_end = simulator_->battery().state_of_charge;
  t.crash = crash_;
  return t;
}

}  // namespace dronebee::runtime
