#include "conditions/battery_above.hpp"

namespace dronebee::conditions {

bt::PortsList BatteryAbove::providedPorts() {
  return {bt::InputPort<double>("percent", 25, "threshold [%] of state of charge").range(0.0, 100.0)};
}

bt::NodeStatus BatteryAbove::tick() {
  const auto percent = getInput<double>("percent");
  if (!percent) return bt::NodeStatus::FAILURE;
  return result(srv().battery().state_of_charge * 100.0 > *percent);
}

}  // namespace dronebee::conditions
