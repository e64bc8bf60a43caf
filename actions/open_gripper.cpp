#include "actions/open_gripper.hpp"

namespace dronebee::actions {

void OpenGripper::command() {
  srv().openGripper();
}

std::optional<bool> OpenGripper::settled(const services::GripperStatus& status, std::string&) {
  if (status.state == services::GripState::kOpen) return true;
  return std::nullopt;
}

}  // namespace dronebee::actions
