<?xml version="1.0"?>
<package format="2">
  <name>auriga_trailers</name>
  <version>0.1.0</version>
  <description>
    Vehicle model of a tractor with N passive trailers (Auriga-alpha case study): vehicle YAML
    loader, ROS-free kinematics core (propagation, virtual-tractor set-point inversion, steady
    states) and the off-line curvature-limit tool.
  </description>
  <maintainer email="adas-trailers@example.org">ADAS trailers team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <build_depend>yaml-cpp</build_depend>
  <exec_depend>yaml-cpp</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
