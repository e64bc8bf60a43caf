#include "actions/release.hpp"

namespace dronebee::actions {

bt::PortsList Release::providedPorts() {
  return {bt::InputPort<double>("opened_by", 0.0, "succeed once the stroke opened this much [m]; 0: when fully open")
              .atLeast(0.0),
          timeoutPort(5.0)};
}

void Release::command() {
  const auto opened_by = input<double>("opened_by");
  opened_by_ = opened_by ? *opened_by : 0.0;
  from_stroke_ = srv().gripperStatus().stroke;
  OpenGripper::command();
}

std::optional<bool> Release::settled(const services::GripperStatus& status, std::string& why) {
  if (opened_by_ > 0.0 && status.stroke <= from_stroke_ - opened_by_) return true;
  return OpenGripper::settled(status, why);
}

}  // namespace dronebee::actions
