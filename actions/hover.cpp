#include "actions/hover.hpp"

#include <vector>

namespace dronebee::actions {

bt::PortsList Hover::providedPorts() {
  return {bt::InputPort<double>("altitude", 1.0, "hover altitude, world z [m]"),
          bt::InputPort<double>("tolerance", 0.05, "position tolerance [m]"),
          bt::InputPort<double>("stable_time", 2.0, "time within tolerance [s]"),
          bt::OutputPort<std::vector<double>>("observation", "{observation_pose}",
                                              "where it settled: x;y;z [m] world; yaw [rad]"),
          timeoutPort(20.0)};
}

std::optional<FlyToAction::Goal> Hover::goal(std::string& why) {
  const auto altitude = getInput<double>("altitude");
  if (!altitude) {
    why = altitude.error();
    return std::nullopt;
  }
  const auto pose = vehiclePose(why);
  if (!pose) return std::nullopt;
  return Goal{{pose->position.x(), pose->position.y(), *altitude}, services::yawOf(pose->orientation)};
}

std::optional<services::SetpointTolerance> Hover::arrival(std::string& why) {
  const auto tolerance = getInput<double>("tolerance");
  const auto stable_time = getInput<double>("stable_time");
  if (!tolerance || !stable_time) {
    why = !tolerance ? tolerance.error() : stable_time.error();
    return std::nullopt;
  }
  services::SetpointTolerance t;
  t.position = *tolerance;
  t.hold_time = *stable_time;
  return t;
}

void Hover::arrived(const Goal& g) {
  setOutput("observation", std::vector<double>{g.position.x(), g.position.y(), g.position.z(), g.yaw});
}

}  // namespace dronebee::actions
