#pragma once
// The simulator half of the mission loop, written once: SimMission drives it in process, the
// dronebee_sim ROS node drives it over topics. One control period:
//   apply(the period's commands)  attitude command, gripper target, then arming (the drone link's
//                                 order: arming resets the emulated autopilot)
//   step(period)                  physics; the energy drawn and a crash are followed here
//   takeSensors()                 what the period produced for the onboard stack, with the
//                                 scenario's link faults applied (SLAM lost or drifting, camera down)
//   truth()                       what only the simulator knows, for reports and experiments
// The truth never goes into the sensor batch: the onboard stack sees only what a drone would.
#include <memory>
#include <vector>

#include "bt_core/clock.hpp"
#include "runtime/mission_config.hpp"
#include "runtime/mission_core.hpp"
#include "runtime/mission_truth.hpp"
#include "services/attitude_command.hpp"
#include "services/battery_state.hpp"
#include "services/camera_frames.hpp"
#include "services/gripper_feedback.hpp"
#include "services/sensor_data.hpp"

namespace dronebee::sim {
class Simulator;
}

namespace dronebee::runtime {

/// The sensor samples one period produced, in the order the onboard stack takes them.
struct SensorBatch {
  std::vector<services::ImuSample> imu;
  std::vector<services::PoseStamped> poses;
  std::vector<services::GripperFeedback> gripper_feedback;
  std::vector<services::RgbdFrame> rgbd;
  services::BatteryState battery;
};

class SimSide {
 public:
  /// The simulator for `config` (its files and scenario knobs, no ground-truth labels), advancing
  /// `clock`, which must read 0.
  SimSide(const MissionConfig& config, bt::SimClock& clock);
  ~SimSide();
  SimSide(const SimSide&) = delete;
  SimSide& operator=(const SimSide&) = delete;

  /// The period's commands (ControlOutput: attitude command when valid, gripper target, arming).
  void apply(const ControlOutput& commands);
  /// A gripper target on its own (the free-running ROS link delivers them apart).
  void setGripperTarget(double stroke);
  void step(bt::Nanoseconds period);
  /// Drains the sensor queues: the samples that became due since the last call.
  SensorBatch takeSensors();
  /// The battery telemetry now (what the flight controller reports).
  services::BatteryState battery() const;
  /// The truth now: the jaw, every apple, the energy drawn, a crash (latched: the first cause).
  PeriodTruth truth() const;
  const std::string& crash() const { return crash_; }

  sim::Simulator& simulator() { return *simulator_; }
  const sim::Simulator& simulator() const { return *simulator_; }

 private:
  MissionConfig config_;
  bt::SimClock& clock_;
  std::unique_ptr<sim::Simulator> simulator_;
  services::EnergyMeter energy_;
  double soc0_ = 0;
  std::string crash_;
};

}  // namespace dronebee::runtime
