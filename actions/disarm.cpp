#include "actions/disarm.hpp"

namespace dronebee::actions {

bt::NodeStatus Disarm::start() {
  if (srv().phase() == services::FlightPhase::kDisarmed) return bt::NodeStatus::SUCCESS;
  const services::FlightCommandResult r = srv().disarm();
  if (!r) return fail("disarm refused: " + r.reason);
  return update();
}

bt::NodeStatus Disarm::update() {
  return srv().phase() == services::FlightPhase::kDisarmed ? bt::NodeStatus::SUCCESS : bt::NodeStatus::RUNNING;
}

}  // namespace dronebee::actions
