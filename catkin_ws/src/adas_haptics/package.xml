<?xml version="1.0"?>
<package format="2">
  <name>adas_haptics</name>
  <version>0.1.0</version>
  <description>
    ADAS transform (curvature limits, virtual-tractor set-point propagation, safety stops), haptic
    steering wheel (simulated and Linux evdev force feedback) and simulated drivers, as nodelets.
  </description>
  <maintainer email="adas-trailers@example.org">ADAS trailers team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>auriga_trailers</depend>
  <depend>auriga_common</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <depend>libopencv-contrib-dev</depend>
  <depend>eigen</depend>
  <depend>image_transport</depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <build_depend>benchmark</build_depend>
  <test_depend>gtest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <nodelet plugin="${prefix}/dashboard_plugins.xml"/>
  </export>
</package>
