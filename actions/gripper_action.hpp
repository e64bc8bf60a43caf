#pragma once
// Base of the gripper leaves (OpenGripper, Grasp, Release): command the jaw once, then watch the
// stroke feedback until it settles in a state the leaf accepts (SUCCESS) or rejects (FAILURE).
// The feedback is read from the second tick on, so a state left over from before the command is
// never taken for its result. Halt and timeout stop the jaw where it is (the stroke it has now is
// commanded), so a halted leaf neither drops nor crushes what it holds.
#include <optional>

#include "actions/timed_action.hpp"

namespace dronebee::actions {

class GripperAction : public TimedAction {
 public:
  using TimedAction::TimedAction;

 protected:
  /// The one command (open() or close()).
  virtual void command() = 0;
  /// true: done; false: failed (`why` set); nullopt: not settled yet.
  virtual std::optional<bool> settled(const services::GripperStatus& status, std::string& why) = 0;
  /// Called once on success.
  virtual void succeeded() {}

  bt::NodeStatus start() override;
  bt::NodeStatus update() override;
  void makeSafe() override;
};

}  // namespace dronebee::actions
