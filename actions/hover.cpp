#include "actions/hover.hpp"

#include <vector>

namespace dronebee::actions {

bt::PortsList Hover::providedPorts() {
  return {bt::InputPort<double>("altitude", 1.0, "hover altitude, world z [m]").above(0.0),
          bt::InputPort<double>("tolerance", 0.05, "position tolerance [m]").above(0.0),
          bt::InputPort<double>("stable_time", 2.0, "time within tolerance [s]").atLeast(0.0),
          bt::OutputPort<std::vector<double>>("observation", "{observation_pose}",
                                              "where it settled: x;y;z [m] world; yaw [rad]"),
          timeoutPort(20.0)};
}

std::optional<FlyToAction::Goal> Hover::goal() {
  const auto altitude = input<double>("altitude");
  const auto pose = altitude ? vehiclePose() : std::nullopt;
  if (!pose) return std::nullopt;
  return Goal{{pose->position.x(), pose->position.y(), *altitude}, services::yawOf(pose->orientation)};
}

std::optional<services::SetpointTolerance> Hover::arrival() {
  auto t = FlyToAction::arrival();
  const auto stable_time = t ? input<double>("stable_time") : std::nullopt;
  if (!stable_time) return std::nullopt;
  t->hold_time = *stable_time;
  return t;
}

void Hover::arrived(const Goal& g) {
  setOutput("observation", std::vector<double>{g.position.x(), g.position.y(), g.position.z(), g.yaw});
}

}  // namespace dronebee::actions
