#include "actions/mark_target.hpp"

#include <stdexcept>

namespace dronebee::actions {

MarkTarget::MarkTarget(const std::string& name, bt::NodeConfig config, const services::MissionServices& s)
    : ServiceLeaf(name, std::move(config), s) {
  const bt::PortBinding* b = binding("state");
  services::FruitState state;
  if (b && !b->entry && !services::fruitStateFromString(b->text, state))
    throw std::runtime_error("state=\"" + b->text + "\" is not one of seen, targeted, grasped, failed, delivered");
}

bt::PortsList MarkTarget::providedPorts() {
  return {bt::InputPort<int>("target", "instance id of the apple"),
          bt::InputPort<std::string>("state", "seen | targeted | grasped | failed | delivered")};
}

bt::NodeStatus MarkTarget::tick() {
  const auto id = getInput<int>("target");
  const auto text = getInput<std::string>("state");
  services::FruitState state;
  if (!id || !text || !services::fruitStateFromString(*text, state)) return bt::NodeStatus::FAILURE;
  return result(srv().markState(*id, state));
}

}  // namespace dronebee::actions
