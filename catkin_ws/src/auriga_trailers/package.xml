<?xml version="1.0"?>
<package format="2">
  <name>auriga_trailers</name>
  <version>0.1.0</version>
  <description>
    Vehicle model of a tractor with N passive trailers (Auriga-alpha case study): vehicle YAML
    loader, ROS-free kinematics core (propagation, virtual-tractor set-point inversion, steady
    states), the off-line curvature-limit tool, and the simulator (plant, terrain, odometry,
    draw-wire hitch sensors, SICK LMS 200, PTZ cameras, lane world, URDF generator) as the
    nodelet auriga_trailers/Simulator (health on /diagnostics), the offscreen PTZ camera (camera
    model, scene, rasterizer). Launch files that run it live in auriga_bringup.
  </description>
  <maintainer email="adas-trailers@example.org">ADAS trailers team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>image_transport</depend>
  <depend>tf2_msgs</depend>
  <depend>topic_tools</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <depend>auriga_common</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>libopencv-contrib-dev</depend>
  <build_depend>benchmark</build_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
