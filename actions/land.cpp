#include "actions/land.hpp"

namespace dronebee::actions {

namespace {
bool onGround(services::FlightPhase p) {
  return p == services::FlightPhase::kIdle || p == services::FlightPhase::kDisarmed;
}
}  // namespace

bt::NodeStatus Land::start() {
  if (onGround(srv().phase())) return bt::NodeStatus::SUCCESS;
  const services::FlightCommandResult r = srv().land();
  if (!r) return fail("landing refused: " + r.reason);
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus Land::update() {
  return onGround(srv().phase()) ? bt::NodeStatus::SUCCESS : bt::NodeStatus::RUNNING;
}

}  // namespace dronebee::actions
