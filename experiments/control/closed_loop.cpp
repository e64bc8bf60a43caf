#include "experiments/control/closed_loop.hpp"

#include <cmath>

#include "control/lee_attitude.hpp"

namespace dronebee::experiments {

ClosedLoop::ClosedLoop(const LoopConfig& config)
    : config_(config),
      sim_(std::make_unique<sim::Simulator>(config.sim, config.seed, &clock_)),
      ekf_(config.ekf),
      controller_(std::make_unique<control::FlightController>(config.controller, clock_)) {}

void ClosedLoop::run(double seconds) {
  const long steps = std::lround(seconds / config_.control_period);
  for (long k = 0; k < steps; ++k) step();
}

void ClosedLoop::step() {
  sim_->step(bt::fromSeconds(config_.control_period));
  for (const services::ImuSample& s : sim_->takeImu()) ekf_.addImu(s);
  for (const services::PoseStamped& p : sim_->takePoses()) ekf_.addPose(p);
  if (ekf_.initialized()) {
    const services::AttitudeCommand cmd = controller_->update(ekf_.state());
    sim_->setArmed(controller_->phase() != services::FlightPhase::kDisarmed);
    sim_->setCommand(cmd);
  }

  const services::VehicleState truth = sim_->groundTruth();
  LoopSample s;
  s.t = time();
  s.position = truth.pose.position;
  s.estimate = ekf_.state().pose.position;
  s.velocity = truth.velocity;
  s.rpy = control::rollPitchYaw(truth.pose.orientation.toRotationMatrix());
  const services::FlightSetpoint sp = controller_->setpoint();
  const services::AxisSetpoint* axes[3] = {&sp.x, &sp.y, &sp.z};
  for (int i = 0; i < 3; ++i) {
    s.setpoint[i] = axes[i]->mode == services::AxisMode::kPosition ? axes[i]->position : s.position[i];
  }
  s.accel_desired = controller_->desiredAcceleration();
  s.accel_fed_back = controller_->filteredAcceleration();
  s.accel_true = truth.acceleration;
  s.roll_command = controller_->lastCommand().roll;
  s.pitch_command = controller_->lastCommand().pitch;
  const services::SaturationReport sat = controller_->saturation();
  s.thrust_percent = sat.thrust_percent;
  s.thrust_saturated = sat.thrust_high || sat.thrust_low;
  s.tilt_saturated = sat.tilt;
  samples_.push_back(s);
}

}  // namespace dronebee::experiments
