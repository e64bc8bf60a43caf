#pragma once
// The mission configuration of a ROS node: the same YAML as `dronebee run` (~config), with the
// same overrides as private parameters (~seed, ~world, ~tree, ~apples, ~battery, ~time_limit,
// ~kill_switch_at, and ~lockstep, ~step_timeout, ~rate). A relative ~config is looked up in the working directory
// (roslaunch's is ROS_HOME), then $DRONEBEE_ROOT, then the source tree the node was built from.
#include <ros/node_handle.h>

#include <string>

#include "runtime/mission_config.hpp"

namespace dronebee::ros {

struct NodeMission {
  runtime::MissionConfig config;
  std::string tree_override;     // resolved path, empty: the config's tree
  double step_timeout_s = 10.0;  // wall seconds to wait for the other node's step (free: for ROS time to move)
  /// ~lockstep: true = one period per SimStep/ControlStep exchange (the simulated mission, as
  /// deterministic as SimMission); false (default) = free-running on ROS time, as on the drone.
  bool lockstep = false;
  /// ~rate (dronebee_sim, free-running): simulated seconds per wall second; 0 = as fast as it can.
  double rate = 1.0;
};

/// Throws std::runtime_error naming the parameter or file.
NodeMission loadNodeMission(const ::ros::NodeHandle& private_nh);

}  // namespace dronebee::ros
