<!-- The vehicle computer of the two-computer split (paper Figure 4): the ROS master, the motor
     interface (the simulator here), the ADAS transform, laser_odom and the recorder. The driver's
     wheel and the dashboard run on the interface PC (interface_pc.launch) over the link.
     Start it through rosrun auriga_bringup two_computers.sh, which sets ROS_MASTER_URI / ROS_IP from
     config/network/link.yaml and checks them:
       rosrun auriga_bringup two_computers.sh vehicle [vehicle:=auriga_off_on] [record:=true] [bag_dir:=...]
     All nodes run on simulated time (/clock from the simulator); the interface PC uses it too. -->
<launch>
  <arg name="vehicle" default="auriga_off_on" doc="vehicle name in config/vehicles"/>
  <arg name="world" default="lane" doc="world name in config/worlds, or a path"/>
  <arg name="sim" default="default" doc="simulator parameters in config/sim, or a path"/>
  <arg name="rate" default="1.0" doc="real-time factor: 1 on a real link"/>
  <arg name="seed" default="1" doc="the simulator's random seed"/>
  <arg name="assist" default="true" doc="false: unaided baseline"/>
  <arg name="start" default="world" doc="world | lane_end"/>
  <arg name="laser_odom" default="true" doc="MRPT laser odometry and /recorded_pose"/>
  <arg name="record" default="true" doc="record the run (rosbag) on the vehicle computer"/>
  <arg name="bag_dir" default="$(eval optenv('AURIGA_BAGS', env('HOME') + '/.ros/auriga_bags') + '/two_computers')"
       doc="where run.bag goes (default: $AURIGA_BAGS/two_computers, else ~/.ros/auriga_bags/two_computers)"/>
  <arg name="adas_file" default="$(find auriga_bringup)/config/adas/adas.yaml" doc="ADAS parameters"/>

  <node pkg="nodelet" type="nodelet" name="vehicle_manager" args="manager" output="screen" required="true">
    <param name="num_worker_threads" value="4"/>
  </node>

  <!-- no lockstep (cmd_sync 0): over a link the vehicle runs at the rate of the clock -->
  <include file="$(find auriga_bringup)/launch/simulation.launch">
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="sim" value="$(arg sim)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="cmd_sync" value="0.0"/>
    <arg name="manager" value="vehicle_manager"/>
    <arg name="map_odom" value="$(eval not laser_odom)"/>
    <arg name="start" value="$(arg start)"/>
  </include>

  <include file="$(find auriga_bringup)/launch/vehicle.launch">
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="assist" value="$(arg assist)"/>
    <arg name="adas_file" value="$(arg adas_file)"/>
    <arg name="manager" value="vehicle_manager"/>
  </include>

  <include if="$(arg laser_odom)" file="$(find auriga_bringup)/launch/laser_odom.launch"/>

  <group if="$(arg record)">
    <!-- JPEG copies of both cameras at 2 Hz, half size, for the bag (the raw images stay local) -->
    <node pkg="nodelet" type="nodelet" name="rear_camera_jpeg"
          args="load adas_haptics/ImageCompressor vehicle_manager --no-bond">
      <remap from="image" to="rear_camera/image_raw"/>
      <param name="rate" value="2.0"/>
      <param name="scale" value="0.5"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="front_camera_jpeg"
          args="load adas_haptics/ImageCompressor vehicle_manager --no-bond">
      <remap from="image" to="front_camera/image_raw"/>
      <param name="rate" value="2.0"/>
      <param name="scale" value="0.5"/>
    </node>
    <!-- /wheel/controls as it arrived over the link: gaps and delays are in the bag -->
    <node pkg="auriga_bringup" type="record_experiment" name="recorder" output="log"
          args="$(arg bag_dir) -O $(arg bag_dir)/run.bag --lz4
                /tf /tf_static /hitch_angles /odom /scan /cmd_vel
                /recorded_pose /laser_odom/odom /laser_odom/pose /laser_odom/status
                /adas/state /wheel/controls /ground_truth/base_link /ground_truth/trailer_1
                /ground_truth/trailer_2 /world_markers
                /rear_camera/image_raw/compressed /front_camera/image_raw/compressed"/>
  </group>
</launch>
