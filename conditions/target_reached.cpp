#include "conditions/target_reached.hpp"

#include "leaf_support/jaw_alignment.hpp"

namespace dronebee::conditions {

bt::PortsList TargetReached::providedPorts() {
  return {bt::InputPort<int>("target", "instance id of the apple"),
          bt::InputPort<double>("standoff", 0.0, "jaw this far before the apple centre [m]").atLeast(0.0),
          bt::InputPort<double>("tolerance", 0.02, "per-axis jaw position tolerance [m]").above(0.0)};
}

bt::NodeStatus TargetReached::tick() {
  const auto id = getInput<int>("target");
  const auto standoff = getInput<double>("standoff");
  const auto tolerance = getInput<double>("tolerance");
  if (!id || !standoff || !tolerance) return bt::NodeStatus::FAILURE;
  const auto fruit = srv().instance(*id);
  if (!fruit) return bt::NodeStatus::FAILURE;
  const services::LocalizationEstimate e = srv().estimate();
  if (e.health != services::LocalizationHealth::kOk) return bt::NodeStatus::FAILURE;
  return result(
      leaf_support::jawAlignment(srv().geometry(), e.state.pose, fruit->position, *standoff).within(*tolerance));
}

}  // namespace dronebee::conditions
