#include "actions/take_off.hpp"

namespace dronebee::actions {

bt::PortsList TakeOff::providedPorts() {
  return {bt::InputPort<double>("altitude", 1.0, "target altitude above the take-off point [m]").above(0.0),
          timeoutPort(20.0)};
}

bt::NodeStatus TakeOff::start() {
  const auto altitude = input<double>("altitude");
  if (!altitude) return bt::NodeStatus::FAILURE;
  const services::FlightCommandResult r = srv().takeOff(*altitude);
  if (!r) return fail("take-off refused: " + r.reason);
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus TakeOff::update() {
  return srv().phase() == services::FlightPhase::kFlying ? bt::NodeStatus::SUCCESS : bt::NodeStatus::RUNNING;
}

void TakeOff::makeSafe() {
  srv().holdPosition();
}

}  // namespace dronebee::actions
