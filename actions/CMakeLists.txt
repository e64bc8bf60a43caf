# Harvesting actions, one node per file pair (runtime/harvest_leaves.hpp registers them with the
# conditions). Depends on bt_core, services and leaf_support only.
dronebee_library(dronebee_actions
  SOURCES
    timed_action.cpp
    fly_to_action.cpp
    gripper_action.cpp
    arm_motors.cpp
    take_off.cpp
    hover.cpp
    detect_fruit.cpp
    select_target.cpp
    open_gripper.cpp
    preshape_jaw.cpp
    visual_servo.cpp
    hold_standoff.cpp
    grasp.cpp
    retreat.cpp
    deliver.cpp
    release.cpp
    return_to_hover.cpp
    land.cpp
    disarm.cpp
    mark_target.cpp
    next_viewpoint.cpp
  PUBLIC_LIBS dronebee_bt dronebee_services dronebee_leaf_support)
