<?xml version="1.0"?>
<package format="2">
  <name>dronebee_ros</name>
  <version>0.1.0</version>
  <description>Drone-Bee nodes and launch files: dronebee_sim (the embedded simulator on ROS
    topics) and dronebee_mission (the onboard mission core on ROS topics), in lockstep.
    Built with plain CMake (ros/CMakeLists.txt) into the build's ros_devel space.</description>
  <maintainer email="dev@drone-bee.invalid">Drone-Bee developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>dronebee_msgs</depend>
  <exec_depend>roslaunch</exec_depend>
</package>
