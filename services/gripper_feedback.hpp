#pragma once
// Feedback of the linear-actuator gripper (Actuonix P16-P class): the stroke as the actuator's
// potentiometer reports it, in volts and converted to metres with the nominal calibration.
#include "bt_core/clock.hpp"

namespace dronebee::services {

struct GripperFeedback {
  bt::Nanoseconds stamp = 0;
  double stroke = 0.0;          // m, from the feedback voltage (0 = jaw fully open)
  double feedback_volts = 0.0;  // potentiometer wiper, as sampled by the ADC
};

}  // namespace dronebee::services
