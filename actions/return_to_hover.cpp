#include "actions/return_to_hover.hpp"

#include <vector>

namespace dronebee::actions {

bt::PortsList ReturnToHover::providedPorts() {
  bt::PortsList ports{bt::InputPort<std::vector<double>>(
      "observation", "{observation_pose}",
      "observation pose x;y;z [m] world; yaw [rad] (Hover, NextViewpoint write it)")};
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
  return Goal{{(*obs)[0], (*obs)[1], (*obs)[2]}, (*obs)[3]};
}

}  // namespace dronebee::actions
