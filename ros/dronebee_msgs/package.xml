<?xml version="1.0"?>
<package format="2">
  <name>dronebee_msgs</name>
  <version>0.1.0</version>
  <description>Drone-Bee messages and nodes (dronebee_sim, dronebee_mission): behavior tree, status changes, tick summaries,
    blackboard changes, service calls, logger statistics, lockstep steps, attitude commands, gripper
    feedback, detections, mission report. Generated with gencpp/genpy from plain
    CMake (ros/CMakeLists.txt).</description>
  <maintainer email="dev@drone-bee.invalid">Drone-Bee developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
</package>
