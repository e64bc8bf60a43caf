#pragma once
// Waiting in lockstep without hanging: process callbacks until a condition holds or a wall-clock
// deadline passes (the other node died or stalled), and report which.
#include <ros/callback_queue.h>
#include <ros/ros.h>

namespace dronebee::ros {

template <class Ready>
bool spinUntil(Ready ready, double timeout_s) {
  const ::ros::WallTime deadline = ::ros::WallTime::now() + ::ros::WallDuration(timeout_s);
  while (!ready()) {
    if (!::ros::ok() || ::ros::WallTime::now() > deadline) return false;
    ::ros::getGlobalCallbackQueue()->callAvailable(::ros::WallDuration(0.002));
  }
  return true;
}

}  // namespace dronebee::ros
