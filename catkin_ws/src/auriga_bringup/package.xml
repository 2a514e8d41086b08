<?xml version="1.0"?>
<package format="2">
  <name>auriga_bringup</name>
  <version>0.2.0</version>
  <description>
    Bringup of the trailer ADAS stack: the launch files that combine the simulator or vehicle,
    the ADAS, the haptic wheel, laser odometry, recording and RViz; the repository's config/
    (vehicles, worlds, sim, adas, rviz, network), installed; the lane-experiment referee and the
    experiment scripts (run_experiments, analyze_bag, record_experiment, two_computers.sh); the
    validation campaign (campaign_drive, ROS-free, and the campaign script on Dask); and the
    stack's integration tests.
  </description>
  <maintainer email="adas-trailers@example.org">ADAS trailers team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>auriga_common</depend>
  <depend>auriga_trailers</depend>
  <depend>adas_haptics</depend>
  <depend>laser_odom</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>topic_tools</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-distributed</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>iproute2</test_depend>
  <test_depend>nftables</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
