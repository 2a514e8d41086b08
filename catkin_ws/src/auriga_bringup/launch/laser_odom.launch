<!-- laser_odom: MRPT ICP laser odometry fused with /odom; publishes /laser_odom/odom,
     /laser_odom/pose, /recorded_pose (every record_period, 270 ms), /laser_odom/status and TF
     map -> odom.
     roslaunch auriga_bringup laser_odom.launch [params:=FILE.yaml] [standalone:=false]
       [manager:=laser_odom_manager] [start_manager:=true] [scan:=/scan] [odom:=/odom]
       [vehicle_file:=config/vehicles/auriga_off_on.yaml]
     standalone: true runs the node (a loader of the same nodelet); false loads the nodelet
     laser_odom/IcpOdometry into `manager` (started here when start_manager is true). -->
<launch>
  <arg name="params" default="$(find auriga_bringup)/config/laser_odom.yaml" doc="laser_odom's parameters (YAML, loaded into the node's namespace)"/>
  <arg name="standalone" default="false" doc="true: the node (a loader of the nodelet); false: the nodelet in manager"/>
  <arg name="manager" default="laser_odom_manager" doc="the nodelet manager to load into (standalone:=false)"/>
  <arg name="start_manager" default="true" doc="start that manager here"/>
  <arg name="scan" default="/scan" doc="the laser scans (sensor_msgs/LaserScan)"/>
  <arg name="odom" default="/odom" doc="the wheel odometry (nav_msgs/Odometry)"/>
  <arg name="vehicle_file" default=""
       doc="vehicle YAML (config/vehicles/*.yaml) that gives max_speed, max_yaw_rate and max_acceleration; empty: the values of params"/>

  <node if="$(eval not standalone and start_manager)" pkg="nodelet" type="nodelet"
        name="$(arg manager)" args="manager" output="screen" required="true"/>

  <node unless="$(arg standalone)" pkg="nodelet" type="nodelet" name="laser_odom"
        args="load laser_odom/IcpOdometry $(arg manager) --no-bond" output="screen" required="true">
    <rosparam command="load" file="$(arg params)"/>
    <param if="$(eval vehicle_file != '')" name="vehicle_file" value="$(arg vehicle_file)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="odom" to="$(arg odom)"/>
  </node>

  <node if="$(arg standalone)" pkg="laser_odom" type="laser_odom_node" name="laser_odom"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params)"/>
    <param if="$(eval vehicle_file != '')" name="vehicle_file" value="$(arg vehicle_file)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="odom" to="$(arg odom)"/>
  </node>
</launch>
