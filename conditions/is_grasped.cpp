#include "conditions/is_grasped.hpp"

namespace dronebee::conditions {

bt::NodeStatus IsGrasped::tick() {
  return result(srv().gripperStatus().state == services::GripState::kHolding);
}

}  // namespace dronebee::conditions
