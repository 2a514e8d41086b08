<!-- Static fixture for checking config/rviz/simulation.rviz without the simulator:
       roslaunch catkin_ws/src/auriga_bringup/test/rviz/fixture.launch
         front_png:=/tmp/front.png rear_png:=/tmp/rear.png
     robot_description from make_urdf, robot_state_publisher on the fixture's joint states,
     static map to odom to base_link 5 m into the fixture's lane, facing its start, and
     fixture_publisher.py for the scan, markers, path and camera images. -->
<launch>
  <arg name="vehicle" default="$(find auriga_bringup)/config/vehicles/auriga_off_on.yaml" doc="the vehicle YAML of the robot model"/>
  <arg name="front_png" default="" doc="image published as the front camera (empty: none)"/>
  <arg name="rear_png" default="" doc="image published as the rear camera (empty: none)"/>
  <param name="robot_description" command="rosrun auriga_trailers make_urdf $(arg vehicle)"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="map_to_odom"
        args="0 0 0 0 0 0 map odom"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="odom_to_base_link"
        args="5 0 0 3.14159265 0 0 odom base_link"/>
  <node pkg="auriga_bringup" type="fixture_publisher.py" name="fixture_publisher"
        output="screen">
    <param name="front_png" value="$(arg front_png)"/>
    <param name="rear_png" value="$(arg rear_png)"/>
  </node>
</launch>
