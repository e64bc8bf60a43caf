#include "actions/timed_action.hpp"

#include <utility>

namespace dronebee::actions {

TimedAction::TimedAction(const std::string& name, bt::NodeConfig config, const services::MissionServices& services,
                         leaf_support::ServiceSet needs)
    : bt::StatefulActionNode(name, std::move(config)), services_(services, *this, needs) {}

bt::PortInfo TimedAction::timeoutPort(double default_seconds) {
  return bt::InputPort<double>("timeout", default_seconds, "give up (vehicle left safe) after this long [s]")
      .atLeast(0.0);
}

bt::NodeStatus TimedAction::fail(std::string why) {
  failure_ = std::move(why);
  return bt::NodeStatus::FAILURE;
}

bt::NodeStatus TimedAction::failSafe(std::string why) {
  makeSafe();
  return fail(std::move(why));
}

double TimedAction::elapsed() const {
  return bt::toSeconds(now() - started_);
}

bt::NodeStatus TimedAction::onStart() {
  failure_.clear();
  started_ = now();
  const auto timeout = input<double>("timeout");
  if (!timeout) return bt::NodeStatus::FAILURE;
  timeout_ = *timeout;
  return start();
}

bt::NodeStatus TimedAction::onRunning() {
  const bt::NodeStatus s = update();
  if (s != bt::NodeStatus::RUNNING || elapsed() < timeout_) return s;
  return failSafe("timed out after " + leaf_support::formatNumber(timeout_) + " s");
}

void TimedAction::onHalted() {
  makeSafe();
}

}  // namespace dronebee::actions
