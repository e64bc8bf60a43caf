#include "actions/fly_to_action.hpp"

namespace dronebee::actions {

bt::PortsList FlyToAction::flyToPorts(double tolerance, double timeout) {
  return {bt::InputPort<double>("tolerance", tolerance, "arrival position tolerance [m]"),
          timeoutPort(timeout)};
}

std::optional<services::SetpointTolerance> FlyToAction::arrival(std::string& why) {
  const auto tolerance = getInput<double>("tolerance");
  if (!tolerance) {
    why = tolerance.error();
    return std::nullopt;
  }
  services::SetpointTolerance t;
  t.position = *tolerance;
  t.hold_time = 0.0;
  return t;
}

std::optional<services::Pose> FlyToAction::vehiclePose(std::string& why) {
  const services::LocalizationEstimate e = srv().estimate();
  if (e.health != services::LocalizationHealth::kOk) {
    why = std::string("localization is ") + toString(e.health);
    return std::nullopt;
  }
  return e.state.pose;
}

bt::NodeStatus FlyToAction::start() {
  std::string why;
  const auto tolerance = arrival(why);
  if (!tolerance) return fail(why);
  const auto g = goal(why);
  if (!g) return fail(why);
  goal_ = *g;
  tolerance_ = *tolerance;
  const services::FlightCommandResult r = srv().goTo(goal_.position, goal_.yaw);
  if (!r) return fail("go-to refused: " + r.reason);
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus FlyToAction::update() {
  if (!srv().setpointReached(tolerance_)) return bt::NodeStatus::RUNNING;
  arrived(goal_);
  return bt::NodeStatus::SUCCESS;
}

void FlyToAction::makeSafe() { srv().holdPosition(); }

}  // namespace dronebee::actions
