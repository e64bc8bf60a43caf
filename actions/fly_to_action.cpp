#include "actions/fly_to_action.hpp"

namespace dronebee::actions {

bt::PortsList FlyToAction::flyToPorts(double tolerance, double timeout) {
  return {bt::InputPort<double>("tolerance", tolerance, "arrival position tolerance [m]").above(0.0),
          timeoutPort(timeout)};
}

std::optional<services::SetpointTolerance> FlyToAction::arrival() {
  const auto tolerance = input<double>("tolerance");
  if (!tolerance) return std::nullopt;
  services::SetpointTolerance t;
  t.position = *tolerance;
  t.hold_time = 0.0;
  return t;
}

std::optional<services::Pose> FlyToAction::vehiclePose() {
  const services::LocalizationEstimate e = srv().estimate();
  if (e.health == services::LocalizationHealth::kOk) return e.state.pose;
  reject(std::string("localization is ") + toString(e.health));
  waiting_for_pose_ = true;
  return std::nullopt;
}

bt::NodeStatus FlyToAction::command() {
  waiting_for_pose_ = false;
  const auto tolerance = arrival();
  const auto g = tolerance ? goal() : std::nullopt;
  if (!g) {
    if (!waiting_for_pose_) return bt::NodeStatus::FAILURE;  // the reason is recorded
    return bt::NodeStatus::RUNNING;                          // retried on the next tick; the timeout bounds the wait
  }
  goal_ = *g;
  tolerance_ = *tolerance;
  const services::FlightCommandResult r = srv().goTo(goal_.position, goal_.yaw);
  if (!r) return fail("go-to refused: " + r.reason);
  commanded_ = true;
  commanded(goal_);
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus FlyToAction::start() {
  commanded_ = false;
  const bt::NodeStatus s = command();
  if (s == bt::NodeStatus::RUNNING && !commanded_) srv().holdPosition();
  return s;
}

bt::NodeStatus FlyToAction::update() {
  if (!commanded_) return command();
  if (!srv().setpointReached(tolerance_)) return bt::NodeStatus::RUNNING;
  arrived(goal_);
  return bt::NodeStatus::SUCCESS;
}

void FlyToAction::makeSafe() {
  srv().holdPosition();
}

}  // namespace dronebee::actions
