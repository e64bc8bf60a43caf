#include "conditions/kill_switch_released.hpp"

namespace dronebee::conditions {

bt::NodeStatus KillSwitchReleased::tick() {
  return result(!srv().killSwitchPressed());
}

}  // namespace dronebee::conditions
