<?xml version="1.0"?>
<package format="2">
  <name>laser_odom</name>
  <version>0.1.0</version>
  <description>
    Laser odometry of the tractor: MRPT ICP scan matching (scan to keyframe, point-to-line
    refinement) fused with wheel odometry; publishes the corrected pose, map->odom (REP-105) and
    the paper's pose record every 270 ms. Offline runner for bags and CARMEN logs.
  </description>
  <maintainer email="adas-trailers@example.org">ADAS trailers team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <depend>auriga_common</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <depend>mrpt2</depend>
  <build_depend>benchmark</build_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-rosbag</exec_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
