#include "actions/retreat.hpp"

#include <cmath>

namespace dronebee::actions {

bt::PortsList Retreat::providedPorts() {
  bt::PortsList ports{bt::InputPort<double>("distance", 0.30, "backward distance along -body x [m]")};
  for (auto& p : flyToPorts(0.05, 10.0)) ports.push_back(std::move(p));
  return ports;
}

std::optional<FlyToAction::Goal> Retreat::goal() {
  const auto distance = input<double>("distance");
  const auto pose = distance ? vehiclePose() : std::nullopt;
  if (!pose) return std::nullopt;
  const double yaw = services::yawOf(pose->orientation);
  return Goal{pose->position - *distance * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0), yaw};
}

}  // namespace dronebee::actions
