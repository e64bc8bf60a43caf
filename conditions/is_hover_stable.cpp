#include "conditions/is_hover_stable.hpp"

namespace dronebee::conditions {

bt::PortsList IsHoverStable::providedPorts() {
  return {bt::InputPort<double>("tolerance", 0.05, "position tolerance [m]").above(0.0),
          bt::InputPort<double>("stable_time", 1.0, "time within tolerance [s]").atLeast(0.0)};
}

bt::NodeStatus IsHoverStable::tick() {
  const auto tolerance = getInput<double>("tolerance");
  const auto stable_time = getInput<double>("stable_time");
  if (!tolerance || !stable_time) return bt::NodeStatus::FAILURE;
  services::SetpointTolerance t;
  t.position = *tolerance;
  t.hold_time = *stable_time;
  return result(srv().setpointReached(t));
}

}  // namespace dronebee::conditions
