#pragma once
// What a DJI-style flight controller accepts (and nothing more): roll and pitch angles, a yaw angle
// or rate, and collective thrust in percent. Our controllers produce this; the simulator's
// emulated autopilot (and, on the drone, the flight-controller bridge) consumes it.
#include "bt_core/clock.hpp"

namespace dronebee::services {

enum class YawMode { kAngle, kRate };

struct AttitudeCommand {
  bt::Nanoseconds stamp = 0;
  double roll = 0.0;   // rad, about body x (FLU), limit +-35 deg
  double pitch = 0.0;  // rad, about body y (FLU), limit +-35 deg
  double yaw = 0.0;    // rad (kAngle) or rad/s (kRate, limit +-150 deg/s)
  YawMode yaw_mode = YawMode::kAngle;
  double thrust_percent = 0.0;  // 0..100 collective
};

}  // namespace dronebee::services
