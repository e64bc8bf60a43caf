#include "conditions/localization_healthy.hpp"

namespace dronebee::conditions {

bt::PortsList LocalizationHealthy::providedPorts() {
  return {bt::InputPort<double>("max_sigma", 0.5, "largest accepted position standard deviation [m]").above(0.0),
          bt::InputPort<double>("grace", 0.0, "how long a loss is tolerated before FAILURE [s]").atLeast(0.0)};
}

bt::NodeStatus LocalizationHealthy::tick() {
  const auto max_sigma = getInput<double>("max_sigma");
  const auto grace = getInput<double>("grace");
  if (!max_sigma || !grace) return bt::NodeStatus::FAILURE;
  const services::LocalizationEstimate e = srv().estimate();
  const bool healthy = e.health == services::LocalizationHealth::kOk && e.position_sigma <= *max_sigma;
  if (healthy) {
    unhealthy_since_ = -1;
    return bt::NodeStatus::SUCCESS;
  }
  // Never healthy yet (kUninitialized) gets no grace: there is nothing to ride out on.
  if (e.health == services::LocalizationHealth::kUninitialized) return bt::NodeStatus::FAILURE;
  if (unhealthy_since_ < 0) unhealthy_since_ = now();
  return result(now() - unhealthy_since_ < bt::fromSeconds(*grace));
}

}  // namespace dronebee::conditions
