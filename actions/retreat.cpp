#include "actions/retreat.hpp"

#include <cmath>

namespace dronebee::actions {

bt::PortsList Retreat::providedPorts() {
  bt::PortsList ports{bt::InputPort<double>("distance", 0.30, "backward distance along -body x [m]")};
  for (auto& p : flyToPorts(0.05, 10.0)) ports.push_back(std::move(p));
  return ports;
}

std::optional<FlyToAction::Goal> Retreat::goal(std::string& why) {
  const auto distance = getInput<double>("distance");
  if (!distance) {
    why = distance.error();
    return std::nullopt;
  }
  const auto pose = vehiclePose(why);
  if (!pose) return std::nullopt;
  const double yaw = services::yawOf(pose->orientation);
  return Goal{pose->position - *distance * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0), yaw};
}

}  // namespace dronebee::actions
