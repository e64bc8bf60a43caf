#include "actions/return_to_hover.hpp"

#include <vector>

namespace dronebee::actions {

bt::PortsList ReturnToHover::providedPorts() {
  bt::PortsList ports{
      bt::InputPort<std::vector<double>>("observation", "{observation_pose}",
                                         "observation pose x;y;z [m] world; yaw [rad] (Hover writes it)"),
      bt::OptionalInputPort<double>("altitude", "overrides the observation pose's z [m]")};
  for (auto& p : flyToPorts(0.05, 30.0)) ports.push_back(std::move(p));
  return ports;
}

std::optional<FlyToAction::Goal> ReturnToHover::goal() {
  const auto obs = input<std::vector<double>>("observation");
  if (!obs || obs->size() != 4) {
    reject(!obs ? "no observation pose (run Hover first, or set observation): " + failureReason()
                : "observation must be x;y;z;yaw, got " + std::to_string(obs->size()) + " numbers");
    return std::nullopt;
  }
  Goal g{{(*obs)[0], (*obs)[1], (*obs)[2]}, (*obs)[3]};
  if (const bt::PortBinding* b = binding("altitude"); b && (b->entry || !b->text.empty())) {
    const auto altitude = input<double>("altitude");
    if (!altitude) return std::nullopt;
    g.position.z() = *altitude;
  }
  return g;
}

}  // namespace dronebee::actions
