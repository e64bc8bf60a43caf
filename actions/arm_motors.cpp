#include "actions/arm_motors.hpp"

namespace dronebee::actions {

using services::FlightPhase;

bt::NodeStatus ArmMotors::start() {
  if (srv().phase() != FlightPhase::kDisarmed) return bt::NodeStatus::SUCCESS;
  const services::FlightCommandResult r = srv().arm();
  if (!r) return fail("arming refused: " + r.reason);
  return update();
}

bt::NodeStatus ArmMotors::update() {
  return srv().phase() != FlightPhase::kDisarmed ? bt::NodeStatus::SUCCESS : bt::NodeStatus::RUNNING;
}

void ArmMotors::makeSafe() {
  srv().disarm();
}

}  // namespace dronebee::actions
