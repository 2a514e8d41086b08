<!-- Everything with the simulator, headless, under simulated time, in one nodelet manager:
     simulator + haptic wheel (sim) + simulated driver + ADAS transform.
     roslaunch auriga_bringup sim_drive.launch vehicle:=auriga_off_on direction:=reverse
               driver:=constant wheel_deg:=30 pedal:=0.5      (or driver:=sim, driver:=unaided)
     roslaunch auriga_bringup sim_drive.launch vehicle:=auriga_off_off world:=flat driver:=aggressive
     plant_vehicle:= simulates another train than the one the ADAS believes (plant mismatch). -->
<launch>
  <arg name="vehicle" default="auriga_off_on" doc="the vehicle the ADAS believes (name in config/vehicles)"/>
  <arg name="plant_vehicle" default="$(arg vehicle)"
       doc="the true train the simulator integrates (name or path); as many trailers as vehicle"/>
  <arg name="world" default="lane" doc="world name in config/worlds, or a path"/>
  <arg name="sim" default="default" doc="simulator parameters in config/sim, or a path"/>
  <arg name="direction" default="reverse" doc="forward | reverse"/>
  <arg name="driver" default="sim"
       doc="sim | unaided | constant | aggressive (full torque lock to lock, random holds, full pedal) | noisy | noisy_unaided"/>
  <arg name="assist" default="$(eval driver not in ('unaided', 'noisy_unaided'))" doc="true: the ADAS transform steers; false: unaided baseline (default from driver)"/>
  <arg name="wheel_deg" default="0.0" doc="constant driver: wheel angle [deg]"/>
  <arg name="pedal" default="0.5" doc="constant driver: pedal [0..1]"/>
  <arg name="start_delay" default="0.5" doc="[s] the simulated driver waits before pressing the pedal"/>
  <arg name="rate" default="3.0" doc="real-time factor of the simulation"/>
  <arg name="seed" default="1" doc="simulator and simulated driver seed"/>
  <arg name="cmd_sync" default="0.03" doc="[s] lockstep of the simulator with /cmd_vel (0 = off)"/>
  <!-- The whole control loop is in the lockstep (simulated driver -> wheel -> ADAS -> simulator):
       a wheel or driver starved by a loaded machine is waited for, not a stale-wheel stop. -->
  <!-- wheel/driver_input only exists with a simulated driver (keyboard and person: none) -->
  <arg name="sync_topics"
       default="$(eval '[wheel/controls]' if driver in ('keyboard', 'none') else '[wheel/controls, wheel/driver_input]')"
       doc="topics besides /cmd_vel the lockstep waits for"/>
  <arg name="cmd_sync_timeout" default="3.0" doc="[s of wall time] longest lockstep wait per topic"/>
  <arg name="sync_outputs" default="[]" doc="consumers' outputs the lockstep waits for within 0.3 s (laser_odom/odom)"/>
  <arg name="adas_file" default="$(find auriga_bringup)/config/adas/adas.yaml" doc="ADAS parameters"/>
  <arg name="wait_for_subscribers" default="[]" doc="topics one node must subscribe to before the simulation starts"/>
  <arg name="rviz" default="false" doc="RViz with config/rviz/driver.rviz"/>
  <arg name="trailers" default="2" doc="number of trailers: the last one leads in reverse"/>
  <arg name="start" default="$(eval 'lane_end' if direction == 'forward' else 'world')"
       doc="world | lane_end: forward runs drive the lane back from its end"/>
  <arg name="map_odom" default="true" doc="identity map->odom (false when laser_odom runs)"/>
  <arg name="lead_topic" default="$(eval 'ground_truth/trailer_' + str(trailers) if direction == 'reverse' else 'ground_truth/base_link')" doc="the leading unit as the driver sees it (default: the last trailer in reverse)"/>
  <arg name="driver_file" default="$(find auriga_bringup)/config/adas/driver.yaml" doc="simulated driver's parameters"/>
  <arg name="plant_vehicle_file" value="$(eval plant_vehicle if '/' in plant_vehicle else find('auriga_bringup') + '/config/vehicles/' + plant_vehicle + '.yaml')"/>
  <arg name="camera_hitch" default="false"
       doc="true: hitch angles from the hitch cameras too (adas_haptics/CameraHitch: /hitch_camera_k/image_raw -> /camera_hitch/hitch_angles), cross-checked by the ADAS against the draw-wire sensors (HITCH_DISAGREE); the simulator renders the hitch cameras only then"/>

  <node pkg="nodelet" type="nodelet" name="sim_manager" args="manager" output="screen" required="true">
    <param name="num_worker_threads" value="4"/>
  </node>

  <include file="$(find auriga_bringup)/launch/simulation.launch">
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="plant_vehicle" value="$(arg plant_vehicle)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="sim" value="$(arg sim)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="cmd_sync" value="$(arg cmd_sync)"/>
    <arg name="sync_topics" value="$(arg sync_topics)"/>
    <arg name="cmd_sync_timeout" value="$(arg cmd_sync_timeout)"/>
    <arg name="sync_outputs" value="$(arg sync_outputs)"/>
    <arg name="wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="manager" value="sim_manager"/>
    <arg name="map_odom" value="$(arg map_odom)"/>
    <arg name="start" value="$(arg start)"/>
  </include>

  <node if="$(arg camera_hitch)" pkg="nodelet" type="nodelet" name="camera_hitch"
        args="load adas_haptics/CameraHitch sim_manager --no-bond" output="screen" required="true">
    <param name="vehicle_file" value="$(eval vehicle if '/' in vehicle else find('auriga_bringup') + '/config/vehicles/' + vehicle + '.yaml')"/>
  </node>

  <include file="$(find auriga_bringup)/launch/vehicle.launch">
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="assist" value="$(arg assist)"/>
    <arg name="adas_file" value="$(arg adas_file)"/>
    <arg name="manager" value="sim_manager"/>
  </include>

  <include file="$(find auriga_bringup)/launch/interface.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="wheel" value="sim"/>
    <arg name="driver" value="$(arg driver)"/>
    <arg name="direction" value="$(arg direction)"/>
    <arg name="wheel_deg" value="$(arg wheel_deg)"/>
    <arg name="pedal" value="$(arg pedal)"/>
    <arg name="start_delay" value="$(arg start_delay)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="lead_topic" value="$(arg lead_topic)"/>
    <arg name="start" value="$(arg start)"/>
    <!-- the start pose (lane_end) is the simulator's: computed from the true train -->
    <arg name="vehicle_file" value="$(arg plant_vehicle_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="driver_file" value="$(arg driver_file)"/>
  </include>
</launch>
