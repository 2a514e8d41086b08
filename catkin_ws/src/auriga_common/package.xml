<?xml version="1.0"?>
<package format="2">
  <name>auriga_common</name>
  <version>0.2.0</version>
  <description>
    What every package of the trailer ADAS stack shares: the one error type of configuration
    checks, units, angles and planar poses, the YAML section reader (library auriga_common_yaml),
    typed ROS parameter reading, yaw/quaternion conversions, and the mutation engine of the
    configuration tests. The core headers are ROS-free; ros_params.h and ros_geometry.h are the
    ROS adapter.
  </description>
  <maintainer email="adas-trailers@example.org">ADAS trailers team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>tf2</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
