#include "actions/gripper_action.hpp"

namespace dronebee::actions {

bt::NodeStatus GripperAction::start() {
  command();
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus GripperAction::update() {
  std::string why;
  const auto done = settled(srv().gripperStatus(), why);
  if (!done) return bt::NodeStatus::RUNNING;
  if (!*done) return fail(why);
  succeeded();
  return bt::NodeStatus::SUCCESS;
}

void GripperAction::makeSafe() {
  srv().freezeGripper();
}

}  // namespace dronebee::actions
