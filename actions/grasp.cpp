#include "actions/grasp.hpp"

namespace dronebee::actions {

void Grasp::command() {
  srv().closeGripper();
}

std::optional<bool> Grasp::settled(const services::GripperStatus& status, std::string& why) {
  switch (status.state) {
    case services::GripState::kHolding:
      return true;
    case services::GripState::kClosedEmpty:
      why = "jaw closed empty (stroke " + leaf_support::formatNumber(status.stroke) + " m): nothing caught";
      return false;
    default:
      return std::nullopt;
  }
}

}  // namespace dronebee::actions
