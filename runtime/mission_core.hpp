#pragma once
// The onboard half of the harvest mission, independent of where its sensor samples come from:
// EKF localization, the perception pipeline and fruit map, the flight controller, the gripper
// judged from stroke feedback, the safety inputs, the leaves and the tree, and the tick schedule.
// The embedded simulator (SimMission) and the dronebee_mission ROS node both drive it the same way:
//   every control period, at clock time t:
//     setBattery(latest telemetry)            (the battery guards read it during the tick)
//     out = control()                          controller on the estimate, tree tick when due
//     -> send out.command / out.gripper_target / out.armed to the autopilot and the gripper
//     feed what arrived during the period, in this order: addImu, addPose, addGripperFeedback,
//     addRgbd (frames go to perception while it is active and the EKF is initialized)
// The clock is the caller's: it must read t when control() runs (a SimClock the simulator
// advances, or one set from /clock). Same clock, same inputs: same commands.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bt_core/tree.hpp"
#include "runtime/mission_config.hpp"
#include "runtime/mission_report.hpp"
#include "runtime/onboard_geometry.hpp"
#include "services/attitude_command.hpp"
#include "services/battery_state.hpp"
#include "services/camera_frames.hpp"
#include "services/flight_control.hpp"
#include "services/fruit_detector.hpp"
#include "services/fruit_map.hpp"
#include "services/gripper_feedback.hpp"
#include "services/localization.hpp"
#include "services/sensor_data.hpp"
#include "services/service_call_logger.hpp"

namespace dronebee::runtime {

/// The detector's boxes for one RGB image.
struct DetectionSet {
  bt::Nanoseconds stamp = 0;  // the image's capture time
  std::vector<services::FruitDetection> detections;
};

/// What one control period asks of the vehicle.
struct ControlOutput {
  /// False until the EKF is initialized: the autopilot keeps its previous (initial) command.
  bool command_valid = false;
  services::AttitudeCommand command;
  bool armed = false;
  /// The gripper stroke target the tick set, m, if it set one this period.
  std::optional<double> gripper_target;
  bt::NodeStatus status = bt::NodeStatus::IDLE;
  bool ticked = false;
};

class MissionCore {
 public:
  /// Builds everything and loads the tree (config.tree, or tree_override / main_tree when given);
  /// throws bt::BuildError for a tree that cannot run here, std::runtime_error for bad files.
  MissionCore(const MissionConfig& config, const OnboardGeometry& geometry, std::shared_ptr<const bt::Clock> clock,
              const std::string& tree_override = "", const std::string& main_tree = "");
  ~MissionCore();
  MissionCore(const MissionCore&) = delete;
  MissionCore& operator=(const MissionCore&) = delete;

  // ---- inputs ------------------------------------------------------------------------------
  void setBattery(const services::BatteryState& b);
  /// The ground station's kill switch (latched: once pressed it stays pressed). The config's
  /// scripted kill_switch_at_s presses it too.
  void setKillSwitch(bool pressed);
  void addImu(const services::ImuSample& s);
  void addPose(const services::PoseStamped& p);
  void addGripperFeedback(const services::GripperFeedback& f);
  /// The RGB-D frames that arrived during the period.
  void addRgbd(const std::vector<services::RgbdFrame>& frames);
  /// Whether RGB-D frames are wanted now (a renderer or a subscriber may skip them otherwise).
  bool wantsFrames() const;

  // ---- one control period ----------------------------------------------------------------------
  ControlOutput control();
  /// Halts the tree (end of the mission).
  void halt();

  // ---- state ---------------------------------------------------------------------------------
  bt::Tree& tree();
  bt::NodeStatus status() const;
  MissionEventLog& events();
  const services::FruitMap& fruitMap() const;
  services::LocalizationEstimate estimate() const;
  const services::AttitudeCommand& lastCommand() const;
  services::FlightPhase phase() const;
  /// Localization health changes, as report notes.
  const std::vector<std::string>& notes() const;
  /// Where the leaves' service calls are logged from now on; null: nowhere.
  void setServiceCallLogger(services::ServiceCallLogger* logger);
  bt::Nanoseconds controlPeriod() const;
  /// Keep a copy of every detector output (off by default) and hand them over, oldest first.
  void recordDetections(bool on);
  std::vector<DetectionSet> takeDetections();
  std::string detectorName() const;

  /// The mission as the onboard stack saw it: tree outcome, attempts from the leaves'
  /// transitions, the confirmed map, battery and energy from the telemetry handed in. What only
  /// ground truth knows is not here: assembleReport() joins the simulator's half when there is one.
  OnboardReport onboardReport(const std::string& outcome) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dronebee::runtime
