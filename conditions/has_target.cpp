#include "conditions/has_target.hpp"

namespace dronebee::conditions {

bt::PortsList HasTarget::providedPorts() {
  return {bt::InputPort<int>("target", "instance id of the apple (from SelectTarget)")};
}

bt::NodeStatus HasTarget::tick() {
  const auto id = getInput<int>("target");
  if (!id) return bt::NodeStatus::FAILURE;
  const auto fruit = srv().instance(*id);
  return result(fruit &&
                (fruit->state == services::FruitState::kSeen || fruit->state == services::FruitState::kTargeted));
}

}  // namespace dronebee::conditions
