#include "actions/select_target.hpp"

#include <stdexcept>

namespace dronebee::actions {

bt::PortsList SelectTarget::providedPorts() {
  return {bt::InputPort<std::string>("policy", "nearest", "nearest | lowest_first | left_to_right"),
          bt::InputPort<double>("max_range", 2.5, "largest vehicle-to-apple distance [m]").above(0.0),
          bt::OutputPort<int>("target", "instance id of the chosen apple"), timeoutPort(3.0)};
}

bt::NodeStatus SelectTarget::select() {
  const auto policy = input<std::string>("policy");
  const auto max_range = input<double>("max_range");
  if (!policy || !max_range) return bt::NodeStatus::FAILURE;
  const services::LocalizationEstimate e = srv().estimate();
  if (e.health != services::LocalizationHealth::kOk) {
    reject(std::string("localization is ") + toString(e.health));
    return bt::NodeStatus::RUNNING;  // retried next tick; the timeout bounds the wait
  }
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
  } catch (const std::invalid_argument& err) {
    return fail(err.what());  // unknown policy (logged by the service call too)
  }
  if (!id) return fail("no apple left that qualifies");
  if (!srv().markState(*id, services::FruitState::kTargeted)) return fail("the map refused to mark the apple targeted");
  setOutput("target", *id);
  return bt::NodeStatus::SUCCESS;
}

}  // namespace dronebee::actions
