#include "actions/deliver.hpp"

#include <vector>

namespace dronebee::actions {

bt::PortsList Deliver::providedPorts() {
  bt::PortsList ports{bt::InputPort<std::vector<double>>("spot", "-0.5;-1.0;1.0", "x;y;z [m], world")};
  for (auto& p : flyToPorts(0.10, 30.0)) ports.push_back(std::move(p));
  return ports;
}

std::optional<FlyToAction::Goal> Deliver::goal() {
  const auto spot = input<std::vector<double>>("spot");
  if (spot && spot->size() != 3)
    reject("spot must be x;y;z, got " + std::to_string(spot->size()) + " numbers");
  const auto pose = spot && spot->size() == 3 ? vehiclePose() : std::nullopt;
  if (!pose) return std::nullopt;
  return Goal{{(*spot)[0], (*spot)[1], (*spot)[2]}, services::yawOf(pose->orientation)};
}

}  // namespace dronebee::actions
