#pragma once
// The harvest mission in the embedded simulator: the onboard MissionCore (EKF, flight controller,
// perception pipeline, fruit map, gripper judge, safety inputs, leaves and tree; see
// mission_core.hpp) plus the simulator, in lockstep on one SimClock:
//   every control period: battery -> core.control() (controller(estimate), tree tick when due) ->
//   autopilot command, gripper target, arming -> simulator step -> IMU/poses/gripper feedback/RGB-D
//   -> core. The ground truth (grasp outcome, crash, delivered fruit, energy) stays on this side.
// Stops on mission end, a crash, or the time limit. Same config and seed, same mission.
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "bt_core/tree.hpp"
#include "runtime/mission_config.hpp"
#include "runtime/mission_report.hpp"
#include "services/attitude_command.hpp"
#include "services/battery_state.hpp"
#include "services/fruit_map.hpp"
#include "services/geometry.hpp"
#include "services/localization.hpp"
#include "services/service_call_logger.hpp"

namespace dronebee::sim {
class Simulator;
}

namespace dronebee::runtime {

class MissionCore;

struct MissionProgress {
  double sim_time_s = 0;
  std::string active_leaf;
  int delivered = 0;
  double battery_soc = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// Numbers worth plotting after a flight, sampled every RunOptions::telemetry_period_s.
struct MissionTelemetry {
  double sim_time_s = 0;
  Eigen::Vector3d position_truth = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_estimate = Eigen::Vector3d::Zero();
  double battery_soc = 0, battery_voltage = 0;
  double thrust_percent = 0;
  // The same moment in full, for recorders (poses, odometry, the command, the battery).
  services::VehicleState truth;
  services::LocalizationEstimate estimate;
  services::AttitudeCommand command;
  services::BatteryState battery;
  std::string active_leaf;  // the tree's running leaf, "" between ticks of none
};

struct RunOptions {
  bool realtime = false;  // pace the loop to the wall clock (for watching); never in tests
  double progress_period_s = 5.0;
  std::function<void(const MissionProgress&)> on_progress;
  std::string tree_override;  // a tree file instead of the config's
  std::string main_tree;      // a BehaviorTree ID instead of main_tree_to_execute
  double telemetry_period_s = 0.1;
  std::function<void(const MissionTelemetry&)> on_telemetry;
};

class SimMission {
 public:
  /// Builds everything; throws bt::BuildError for a tree that cannot run here, std::runtime_error
  /// for a bad configuration.
  SimMission(const MissionConfig& config, const RunOptions& options = {});
  ~SimMission();

  /// Flies until the tree finishes, the vehicle crashes or the time limit passes.
  MissionReport run();
  /// One control period (for tests that want to watch the loop).
  bt::NodeStatus step();

  bt::Tree& tree();
  sim::Simulator& simulator();
  const services::FruitMap& fruitMap() const;
  /// Where the leaves' service calls are logged from now on (a ROS recorder, say); null: nowhere.
  void setServiceCallLogger(services::ServiceCallLogger* logger);
  const MissionConfig& config() const { return config_; }
  /// The onboard half (estimate, commands, events), for loggers that record it.
  MissionCore& core();

 private:
  struct Impl;
  MissionConfig config_;
  RunOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dronebee::runtime
