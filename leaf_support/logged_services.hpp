#pragma once
// What a harvesting leaf sees of the MissionServices: the services it declared it needs (checked
// when the tree is built) and one call per service operation, each logged to the mission's
// ServiceCallLogger with the leaf's path as caller and the tick's clock reading as stamp. Text is
// formatted only when the logger is enabled, so the default (null) logger costs one virtual call.
//
// Shared by dronebee_conditions and dronebee_actions (actions depend on conditions, never the
// other way round).
#include <optional>
#include <string>
#include <vector>

#include "bt_core/tree_node.hpp"
#include "services/mission_services.hpp"

namespace dronebee::leaf_support {

/// Bit set of the services a leaf needs (ServiceSet = any | of the kNeed* values).
using ServiceSet = unsigned;
constexpr ServiceSet kNeedFlight = 1u << 0;
constexpr ServiceSet kNeedLocalization = 1u << 1;
constexpr ServiceSet kNeedFruitMap = 1u << 2;
constexpr ServiceSet kNeedPerception = 1u << 3;
constexpr ServiceSet kNeedGripper = 1u << 4;
constexpr ServiceSet kNeedKillSwitch = 1u << 5;
constexpr ServiceSet kNeedBattery = 1u << 6;
constexpr ServiceSet kNeedSearch = 1u << 7;

/// The MissionServices field names of the set services, e.g. {"flight", "localization"}.
std::vector<std::string> serviceNames(ServiceSet needs);
/// The services of `needs` that `services` leaves null.
ServiceSet missingServices(const services::MissionServices& services, ServiceSet needs);

class LoggedServices {
 public:
  /// Throws std::runtime_error naming the leaf (its registration ID) and every missing service
  /// when `services` lacks one the leaf needs; the tree builder turns it into a BuildError with
  /// the file and line of the node.
  LoggedServices(const services::MissionServices& services, const bt::TreeNode& caller, ServiceSet needs);

  const services::VehicleGeometry& geometry() const { return s_.geometry; }

  // flight control
  services::FlightCommandResult arm();
  services::FlightCommandResult disarm();
  services::FlightCommandResult takeOff(double altitude);
  services::FlightCommandResult holdPosition();
  services::FlightCommandResult goTo(const Eigen::Vector3d& position, double yaw);
  services::FlightCommandResult setSetpoint(const services::FlightSetpoint& setpoint);
  services::FlightCommandResult land();
  services::FlightPhase phase() const;
  bool setpointReached(const services::SetpointTolerance& tolerance) const;

  // localization
  services::LocalizationEstimate estimate() const;

  // fruit map
  std::vector<services::FruitInstance> instances() const;
  std::optional<services::FruitInstance> instance(int id) const;
  /// Throws std::invalid_argument for an unknown policy (as the map does), after logging it.
  std::optional<int> selectTarget(const services::TargetQuery& query) const;
  bool markState(int id, services::FruitState state);

  // perception
  void setMapping(bool on);
  void setMinConfidence(double confidence);
  services::PerceptionStatus perceptionStatus() const;
  bool track(int id);
  void stopTracking();
  services::TargetEstimate target() const;

  // gripper
  void openGripper();
  void closeGripper();
  void setStroke(double stroke);
  services::GripperStatus gripperStatus() const;
  /// Commands the stroke the jaw has now: it stops where it is.
  void freezeGripper();

  // safety
  bool killSwitchPressed() const;
  services::BatteryState battery() const;

  // rig search
  void configureSearch(const services::RigRegion& region, const services::SearchParams& params);
  void observeFrom(const services::Pose& vehicle);
  std::optional<services::Viewpoint> nextViewpoint(const services::Pose& from);
  services::SearchStatus searchStatus() const;

 private:
  template <class Describe>
  void log(const char* service, bool ok, Describe&& describe) const;
  template <class Request>
  services::FlightCommandResult logged(const char* service, Request&& request,
                                       services::FlightCommandResult result) const;

  services::MissionServices s_;
  const bt::TreeNode& caller_;
};

/// Text helpers for log records and failure reasons.
std::string formatNumber(double v);
std::string formatVector(const Eigen::Vector3d& v);

}  // namespace dronebee::leaf_support
