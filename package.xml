<?xml version="1.0"?>
<package format="3">
  <name>dronebee</name>
  <version>0.1.0</version>
  <description>
    Drone-Bee: a deterministic behavior-tree mission framework (BT.CPP v4 XML) and the autonomy
    stack for GPS-denied aerial fruit harvesting, with an embedded simulator. Built with plain
    CMake against Debian 12's ROS 1 packages.
  </description>
  <maintainer email="dev@drone-bee.invalid">Drone-Bee developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>libceres-dev</depend>
  <depend>liboctomap-dev</depend>
  <depend>tinyxml2</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>

  <build_depend>genmsg</build_depend>
  <build_depend>gencpp</build_depend>
  <build_depend>genpy</build_depend>

  <test_depend>gtest</test_depend>
  <test_depend>gmock</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>benchmark</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
