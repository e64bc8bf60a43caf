#include "actions/select_target.hpp"

#include <stdexcept>

namespace dronebee::actions {

bt::PortsList SelectTarget::providedPorts() {
  return {bt::InputPort<std::string>("policy", "nearest", "nearest | lowest_first | left_to_right"),
          bt::InputPort<double>("max_range", 2.5, "largest vehicle-to-apple distance [m]"),
          bt::OutputPort<int>("target", "instance id of the chosen apple")};
}

bt::NodeStatus SelectTarget::tick() {
  const auto policy = getInput<std::string>("policy");
  const auto max_range = getInput<double>("max_range");
  if (!policy || !max_range) return bt::NodeStatus::FAILURE;
  const services::LocalizationEstimate e = srv().estimate();
  if (e.health != services::LocalizationHealth::kOk) return bt::NodeStatus::FAILURE;
  const services::Pose& pose = e.state.pose;
  services::TargetQuery q;
  q.policy = *policy;
  q.vehicle = pose.position;
  q.viewpoint = pose.position + pose.orientation * srv().geometry().camera_body;
  q.yaw = services::yawOf(pose.orientation);
  q.max_range = *max_range;
  std::optional<int> id;
  try {
    id = srv().selectTarget(q);
  } catch (const std::invalid_argument&) {
    return bt::NodeStatus::FAILURE;  // unknown policy (logged by the service call)
  }
  if (!id || !srv().markState(*id, services::FruitState::kTargeted)) return bt::NodeStatus::FAILURE;
  setOutput("target", *id);
  return bt::NodeStatus::SUCCESS;
}

}  // namespace dronebee::actions
