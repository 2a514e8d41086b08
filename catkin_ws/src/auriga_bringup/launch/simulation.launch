<!-- The simulated Auriga-alpha with its trailers in a world.
     roslaunch auriga_bringup simulation.launch vehicle:=auriga_off_on [plant_vehicle:=...] [world:=lane] [rviz:=true]
       [rate:=1.0] [seed:=1] [duration:=0] [sim:=default] [manager:=NAME] [map_odom:=true]
       [stats_file:=PATH] [wait_for_subscribers:="[/scan, /odom]"]
       [cmd_sync:=0.03] [sync_topics:="[wheel/controls]"] [cmd_sync_timeout:=0.5]
       [sync_outputs:="[laser_odom/odom]"] [sync_outputs_window:=0.3]
     vehicle/world/sim: a name in config/vehicles|worlds|sim, or a path to a YAML file.
     plant_vehicle: the true train the simulator integrates (default: vehicle, the one the ADAS
     believes); it must have as many trailers. The sim file's plant.perturbation (drawn from seed)
     changes it further. The robot model (URDF) and the ground truth follow the plant.
     rate: real-time factor (simulated s per wall s), 0 = as fast as possible (headless).
     Every node here runs on /clock (use_sim_time), which the simulator drives. -->
<launch>
  <arg name="vehicle" default="auriga_off_on" doc="the vehicle the ADAS believes (name or path)"/>
  <arg name="plant_vehicle" default="$(arg vehicle)"
       doc="the true train the simulator integrates (name or path); as many trailers as vehicle"/>
  <arg name="world" default="lane" doc="world name in config/worlds, or a path"/>
  <arg name="sim" default="default" doc="simulator parameters in config/sim, or a path"/>
  <arg name="rviz" default="false" doc="RViz with config/rviz/simulation.rviz"/>
  <arg name="rate" default="1.0" doc="real-time factor (0: as fast as possible)"/>
  <arg name="seed" default="1" doc="the simulator's random seed (sensor noise, faults)"/>
  <!-- lockstep with the controller on /cmd_vel: at most this far ahead [s]; 0 = off -->
  <arg name="cmd_sync" default="0.0" doc="[s] lockstep with the controller on /cmd_vel: at most this far ahead (0 = off)"/>
  <!-- more topics of the control loop the lockstep waits for (by arrival), e.g. the wheel's -->
  <arg name="sync_topics" default="[]" doc="more topics of the control loop the lockstep waits for (by arrival)"/>
  <!-- outputs of consumers that lag by design (laser_odom/odom), waited for within their window -->
  <arg name="sync_outputs" default="[]" doc="outputs of consumers that lag by design (laser_odom/odom), waited for within sync_outputs_window"/>
  <arg name="sync_outputs_window" default="0.3" doc="[s] how far those outputs may lag"/>
  <!-- [s of wall time] longest lockstep wait; past it that topic counts as lost until it is back -->
  <arg name="cmd_sync_timeout" default="0.5" doc="[s of wall time] longest lockstep wait; past it the topic counts as lost until it is back"/>
  <!-- start pose: world (the world file's) or lane_end (to drive the lane back forwards) -->
  <arg name="start" default="world" doc="start pose: world (the world file's) | lane_end (to drive the lane back forwards)"/>
  <!-- simulated seconds before the simulator stops (and the launch with it); 0 = forever -->
  <arg name="duration" default="0" doc="[s] simulated time before the simulator stops (and the launch with it); 0 = forever"/>
  <!-- empty: standalone node; otherwise load the nodelet into this manager -->
  <arg name="manager" default="" doc="empty: standalone node; otherwise load the nodelet into this manager"/>
  <!-- identity map -> odom while laser_odom is not running (set false when it runs) -->
  <arg name="map_odom" default="true" doc="identity map -&gt; odom while laser_odom is not running (false when it runs)"/>
  <!-- the first step waits until each of these topics has a subscriber (e.g. a recorder) -->
  <arg name="wait_for_subscribers" default="[]" doc="the first step waits until each of these topics has a subscriber"/>
  <!-- when the simulator stops, messages published per topic are written here (YAML) -->
  <arg name="stats_file" default="" doc="when the simulator stops, the messages published per topic are written here (YAML)"/>

  <arg name="config" value="$(find auriga_bringup)/config"/>
  <arg name="vehicle_file" value="$(eval vehicle if '/' in vehicle else config + '/vehicles/' + vehicle + '.yaml')"/>
  <arg name="plant_vehicle_file" value="$(eval plant_vehicle if '/' in plant_vehicle else config + '/vehicles/' + plant_vehicle + '.yaml')"/>
  <arg name="world_file" value="$(eval world if '/' in world else config + '/worlds/' + world + '.yaml')"/>
  <arg name="sim_file" value="$(eval sim if '/' in sim else config + '/sim/' + sim + '.yaml')"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description"
         command="rosrun auriga_trailers make_urdf $(arg plant_vehicle_file) $(arg sim_file) $(arg seed)"/>

  <node if="$(eval manager == '')" pkg="auriga_trailers" type="simulator_node" name="simulator"
        output="screen" required="true">
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="plant_vehicle_file" value="$(arg plant_vehicle_file)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="sim_file" value="$(arg sim_file)"/>
    <param name="real_time_factor" value="$(arg rate)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="cmd_sync" value="$(arg cmd_sync)"/>
    <param name="cmd_sync_timeout" value="$(arg cmd_sync_timeout)"/>
    <rosparam param="sync_topics" subst_value="true">$(arg sync_topics)</rosparam>
    <rosparam param="sync_outputs" subst_value="true">$(arg sync_outputs)</rosparam>
    <param name="sync_outputs_window" value="$(arg sync_outputs_window)"/>
    <param name="start" value="$(arg start)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="stats_file" value="$(arg stats_file)"/>
    <rosparam param="wait_for_subscribers" subst_value="true">$(arg wait_for_subscribers)</rosparam>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="simulator"
        args="load auriga_trailers/Simulator $(arg manager) --no-bond" output="screen" required="true">
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="plant_vehicle_file" value="$(arg plant_vehicle_file)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="sim_file" value="$(arg sim_file)"/>
    <param name="real_time_factor" value="$(arg rate)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="cmd_sync" value="$(arg cmd_sync)"/>
    <param name="cmd_sync_timeout" value="$(arg cmd_sync_timeout)"/>
    <rosparam param="sync_topics" subst_value="true">$(arg sync_topics)</rosparam>
    <rosparam param="sync_outputs" subst_value="true">$(arg sync_outputs)</rosparam>
    <param name="sync_outputs_window" value="$(arg sync_outputs_window)"/>
    <param name="start" value="$(arg start)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="stats_file" value="$(arg stats_file)"/>
    <rosparam param="wait_for_subscribers" subst_value="true">$(arg wait_for_subscribers)</rosparam>
  </node>

  <!-- trailer transforms from the hitch angles (hitch_i revolute about -z: position = beta_i) -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <remap from="joint_states" to="hitch_angles"/>
    <param name="publish_frequency" value="100.0"/>
  </node>

  <node if="$(arg map_odom)" pkg="tf2_ros" type="static_transform_publisher" name="map_to_odom"
        args="0 0 0 0 0 0 map odom"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(arg config)/rviz/simulation.rviz"/>
</launch>
