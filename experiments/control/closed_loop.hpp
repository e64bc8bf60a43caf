#pragma once
// The closed loop every control experiment runs: simulator (1 kHz physics, IMU, SLAM-like pose
// sensor) -> EKF -> flight controller (100 Hz) -> emulated DJI autopilot. The controller only
// ever sees the EKF's estimate; ground truth is read for scoring only.
#include <cstdint>
#include <memory>
#include <vector>

#include "bt_core/clock.hpp"
#include "control/flight_controller.hpp"
#include "estimation/error_state_ekf.hpp"
#include "sim/simulator.hpp"

namespace dronebee::experiments {

struct LoopConfig {
  sim::SimulatorConfig sim;
  control::FlightControllerConfig controller;
  estimation::EkfConfig ekf;
  std::uint64_t seed = 1;
  double control_period = 0.01;  // s
};

/// One control period, as recorded for scoring and plots.
struct LoopSample {
  double t = 0.0;                                      // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // truth
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();  // EKF
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // truth
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       // truth, rad
  Eigen::Vector3d setpoint = Eigen::Vector3d::Zero();  // position-mode targets (else truth)
  Eigen::Vector3d accel_desired = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_fed_back = Eigen::Vector3d::Zero();  // what the thrust law was fed
  Eigen::Vector3d accel_true = Eigen::Vector3d::Zero();      // truth, gravity-free, world
  double roll_command = 0.0;                                 // rad, to the autopilot
  double pitch_command = 0.0;                                // rad
  double thrust_percent = 0.0;
  bool thrust_saturated = false;
  bool tilt_saturated = false;
};

class ClosedLoop {
 public:
  explicit ClosedLoop(const LoopConfig& config);

  /// Runs whole control periods for `seconds`, recording each.
  void run(double seconds);
  /// Runs until `done()` or `timeout` seconds; returns whether `done()` became true.
  template <typename Done>
  bool runUntil(Done done, double timeout) {
    const double end = time() + timeout;
    while (time() < end) {
      if (done()) return true;
      step();
    }
    return done();
  }
  void step();

  double time() const { return bt::toSeconds(clock_.now()); }
  sim::Simulator& sim() { return *sim_; }
  control::FlightController& controller() { return *controller_; }
  estimation::ErrorStateEkf& ekf() { return ekf_; }
  const std::vector<LoopSample>& samples() const { return samples_; }

 private:
  LoopConfig config_;
  bt::SimClock clock_;
  std::unique_ptr<sim::Simulator> sim_;
  estimation::ErrorStateEkf ekf_;
  std::unique_ptr<control::FlightController> controller_;
  std::vector<LoopSample> samples_;
};

}  // namespace dronebee::experiments
