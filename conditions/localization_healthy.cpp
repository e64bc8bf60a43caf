#include "conditions/localization_healthy.hpp"

namespace dronebee::conditions {

bt::PortsList LocalizationHealthy::providedPorts() {
  return {bt::InputPort<double>("max_sigma", 0.5, "largest accepted position standard deviation [m]")};
}

bt::NodeStatus LocalizationHealthy::tick() {
  const auto max_sigma = getInput<double>("max_sigma");
  if (!max_sigma) return bt::NodeStatus::FAILURE;
  const services::LocalizationEstimate e = srv().estimate();
  return result(e.health == services::LocalizationHealth::kOk && e.position_sigma <= *max_sigma);
}

}  // namespace dronebee::conditions
