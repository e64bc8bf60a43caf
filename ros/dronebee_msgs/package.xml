<?xml version="1.0"?>
<package format="2">
  <name>dronebee_msgs</name>
  <version>0.1.0</version>
  <description>Drone-Bee mission log messages: behavior tree, status changes, tick summaries,
    blackboard changes, service calls, logger statistics. Generated with gencpp/genpy from plain
    CMake (ros/CMakeLists.txt).</description>
  <maintainer email="dev@drone-bee.invalid">Drone-Bee developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>std_msgs</depend>
</package>
