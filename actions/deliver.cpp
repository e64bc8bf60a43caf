#include "actions/deliver.hpp"

#include <vector>

namespace dronebee::actions {

bt::PortsList Deliver::providedPorts() {
  bt::PortsList ports{
      bt::InputPort<std::vector<double>>("spot", "-0.5;-1.0;1.0", "x;y;z [m], world"),
      bt::InputPort<double>("radius", 0.0, "stop this far short of the spot, horizontally [m]").atLeast(0.0),
      bt::InputPort<double>("arrival_speed", 0.10, "arrived once slower than this [m/s]").above(0.0)};
  for (auto& p : flyToPorts(0.10, 30.0)) ports.push_back(std::move(p));
  return ports;
}

std::optional<services::SetpointTolerance> Deliver::arrival() {
  auto t = FlyToAction::arrival();
  const auto speed = t ? input<double>("arrival_speed") : std::nullopt;
  if (!speed) return std::nullopt;
  t->velocity = *speed;
  return t;
}

std::optional<FlyToAction::Goal> Deliver::goal() {
  const auto spot = input<std::vector<double>>("spot");
  if (spot && spot->size() != 3) reject("spot must be x;y;z, got " + std::to_string(spot->size()) + " numbers");
  const auto radius = spot && spot->size() == 3 ? input<double>("radius") : std::nullopt;
  const auto pose = radius ? vehiclePose() : std::nullopt;
  if (!pose) return std::nullopt;
  Eigen::Vector3d goal((*spot)[0], (*spot)[1], (*spot)[2]);
  const Eigen::Vector2d off = pose->position.head<2>() - goal.head<2>();
  if (*radius > 0.0) {  // the nearest point of the disc (where the vehicle is, when inside it)
    goal.head<2>() =
        off.norm() > *radius ? (goal.head<2>() + *radius * off.normalized()).eval() : pose->position.head<2>();
  }
  return Goal{goal, services::yawOf(pose->orientation)};
}

}  // namespace dronebee::actions
