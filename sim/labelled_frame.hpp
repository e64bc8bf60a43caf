#pragma once
// An RGB-D frame with what the simulator knows of it: the apples' boxes and instance mask. For
// experiments, datasets and tests; the onboard stack gets the services::RgbdFrame part only
// (runtime/sim/sim_side.cpp slices it off), as a drone's camera gives no labels.
#include "services/camera_frames.hpp"
#include "services/ground_truth.hpp"

namespace dronebee::sim {

struct LabelledRgbdFrame : services::RgbdFrame {
  services::FrameLabels labels;  // empty when labels are off
};

}  // namespace dronebee::sim
