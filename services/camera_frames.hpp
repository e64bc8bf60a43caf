#pragma once
// Camera frames as the stack receives them: a stereo pair (grey, possibly captured with a skew
// between the two cameras) and an RGB-D frame (colour and depth registered to it). What a drone's
// cameras give, nothing more: the simulator's ground-truth labels travel apart
// (sim::LabelledRgbdFrame), to experiments only. Plain buffers; see sensor_data.hpp.
#include "services/sensor_data.hpp"

namespace dronebee::services {

/// left.stamp and right.stamp are each camera's own capture time; they differ by the rig's skew.
struct StereoFrame {
  Image left;   // cam0, channels = 1
  Image right;  // cam1, channels = 1
};

struct RgbdFrame {
  Image color;       // channels = 3, RGB
  DepthImage depth;  // registered to color, metres, 0 = invalid
};

}  // namespace dronebee::services
