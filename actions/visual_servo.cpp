#include "actions/visual_servo.hpp"

#include <algorithm>

#include "conditions/jaw_alignment.hpp"

namespace dronebee::actions {

bt::PortsList VisualServo::providedPorts() {
  return {bt::InputPort<int>("target", "instance id of the apple"),
          bt::InputPort<double>("standoff", 0.0, "stop the jaw this far before the apple centre [m]"),
          bt::InputPort<double>("approach_speed", 0.15, "largest forward (x) speed [m/s]"),
          bt::InputPort<double>("tolerance", 0.02, "per-axis jaw position tolerance [m]"),
          bt::InputPort<double>("stable_time", 0.3, "time the jaw stays within tolerance [s]"),
          timeoutPort(20.0)};
}

bt::NodeStatus VisualServo::start() {
  const auto target = input<int>("target");
  const auto standoff = input<double>("standoff");
  const auto speed = input<double>("approach_speed");
  const auto tolerance = input<double>("tolerance");
  const auto stable_time = input<double>("stable_time");
  if (!target || !standoff || !speed || !tolerance || !stable_time) return bt::NodeStatus::FAILURE;
  target_ = *target;
  standoff_ = *standoff;
  speed_ = *speed;
  tolerance_ = *tolerance;
  stable_time_ = *stable_time;
  within_since_ = -1;
  if (!srv().track(target_)) return fail("target " + std::to_string(target_) + " is not in the map");
  yaw_ = services::yawOf(srv().estimate().state.pose.orientation);
  return update();
}

bt::NodeStatus VisualServo::update() {
  const services::TargetEstimate apple = srv().target();
  if (apple.source == services::TargetSource::kNone)
    return failSafe("target " + std::to_string(target_) + " lost: no track and no map estimate");
  const services::Pose pose = srv().estimate().state.pose;
  const conditions::JawAlignment a = conditions::jawAlignment(srv().geometry(), pose, apple.position, standoff_);

  if (a.within(tolerance_)) {
    if (within_since_ < 0) within_since_ = now();
    if (bt::toSeconds(now() - within_since_) >= stable_time_) {
      makeSafe();  // hold the jaw at the apple, stop tracking
      return bt::NodeStatus::SUCCESS;
    }
  } else {
    within_since_ = -1;
  }

  services::FlightSetpoint sp;
  sp.x = services::AxisSetpoint::moveAt(std::clamp(kApproachGain * a.error.x(), -speed_, speed_));
  sp.y = services::AxisSetpoint::holdAt(a.airframe_goal.y());
  sp.z = services::AxisSetpoint::holdAt(a.airframe_goal.z());
  sp.yaw = services::AxisSetpoint::holdAt(yaw_);
  const services::FlightCommandResult r = srv().setSetpoint(sp);
  if (!r) return failSafe("servo setpoint refused: " + r.reason);
  return bt::NodeStatus::RUNNING;
}

void VisualServo::makeSafe() {
  srv().holdPosition();
  srv().stopTracking();
}

}  // namespace dronebee::actions
