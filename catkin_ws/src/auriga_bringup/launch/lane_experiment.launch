<!-- One lane experiment, headless, under simulated time, faster than real time:
     simulator, haptic wheel, simulated driver, ADAS transform, laser_odom, recorder, referee.
     roslaunch auriga_bringup lane_experiment.launch vehicle:=auriga_off_on direction:=reverse
               driver:=sim assist:=true [rate:=3] [name:=...] [plant_vehicle:=...] [sim:=campaign]
     driver:=aggressive swings the wheel lock to lock (driver_model.h); plant_vehicle:= and the sim
     file's plant.perturbation make the simulated train differ from the one the ADAS believes
     (the referee judges the true one).
     Ends by itself (the referee exits): end of the lane, jackknife, inter-unit collision,
     leaving the lane, a safety stop or the time limit; it says which and writes
     $AURIGA_BAGS/<name>/run.bag and outcome.json (bag_dir:=). -->
<launch>
  <arg name="vehicle" default="auriga_off_on" doc="the vehicle the ADAS believes"/>
  <arg name="plant_vehicle" default="$(arg vehicle)"
       doc="the true train the simulator integrates and the referee judges (name or path)"/>
  <arg name="sim" default="default" doc="simulator parameters in config/sim, or a path"/>
  <arg name="direction" default="reverse" doc="forward | reverse"/>
  <arg name="driver" default="sim" doc="sim | unaided | constant | aggressive | noisy | noisy_unaided"/>
  <arg name="assist" default="$(eval driver not in ('unaided', 'noisy_unaided'))" doc="true: the ADAS transform steers; false: unaided baseline (default from driver)"/>
  <arg name="world" default="lane" doc="world name in config/worlds, or a path"/>
  <arg name="rate" default="3.0" doc="real-time factor"/>
  <arg name="seed" default="1" doc="simulated driver: the aggressive driver's holds, the noisy driver's hands"/>
  <arg name="max_duration" default="400" doc="[s] of simulated time"/>
  <arg name="laser_odom" default="true" doc="run the MRPT laser odometry and record /recorded_pose"/>
  <arg name="name" default="$(eval vehicle + '_' + direction + ('_assisted' if str(assist).lower() == 'true' else '_unaided'))" doc="the run's name (default: VEHICLE_DIRECTION_assisted|unaided): its bag directory"/>
  <arg name="bag_dir" default="$(eval optenv('AURIGA_BAGS', env('HOME') + '/.ros/auriga_bags') + '/' + name)"
       doc="where run.bag and outcome.json go (default: $AURIGA_BAGS/NAME, else ~/.ros/auriga_bags/NAME)"/>
  <arg name="record" default="true" doc="record the run (rosbag) into bag_dir"/>
  <arg name="monitor_required" default="true" doc="the run ends when the referee exits (false in rostests)"/>
  <arg name="wheel_deg" default="0.0" doc="constant driver: wheel angle [deg]"/>
  <arg name="pedal" default="0.5" doc="constant driver: pedal [0..1]"/>
  <arg name="camera_hitch" default="false"
       doc="true: the hitch cameras too (adas_haptics/CameraHitch -> /camera_hitch/hitch_angles), cross-checked by the ADAS against the draw-wire sensors (HITCH_DISAGREE, adas.hitch_disagree_action); the simulator renders the hitch cameras only then"/>
  <arg name="adas_file" default="$(find auriga_bringup)/config/adas/adas.yaml" doc="ADAS parameters (config/adas/adas.yaml)"/>

  <arg name="config" value="$(find auriga_bringup)/config"/>
  <arg name="plant_vehicle_file" value="$(eval plant_vehicle if '/' in plant_vehicle else config + '/vehicles/' + plant_vehicle + '.yaml')"/>

  <include file="$(find auriga_bringup)/launch/sim_drive.launch">
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="plant_vehicle" value="$(arg plant_vehicle)"/>
    <arg name="sim" value="$(arg sim)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="direction" value="$(arg direction)"/>
    <arg name="driver" value="$(arg driver)"/>
    <arg name="assist" value="$(arg assist)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="wheel_deg" value="$(arg wheel_deg)"/>
    <arg name="pedal" value="$(arg pedal)"/>
    <arg name="camera_hitch" value="$(arg camera_hitch)"/>
    <arg name="adas_file" value="$(arg adas_file)"/>
    <!-- the driver waits until laser_odom runs, so that its map starts at the true start pose -->
    <arg name="start_delay" value="5.0"/>
    <arg name="map_odom" value="$(eval not laser_odom)"/>
    <!-- laser_odom in the lockstep too: on a loaded machine it must not fall behind the run -->
    <arg name="sync_outputs" value="$(eval '[laser_odom/odom]' if laser_odom else '[]')"/>
  </include>

  <!-- JPEG copies of both cameras at 2 Hz, half size, for the bag -->
  <node pkg="nodelet" type="nodelet" name="rear_camera_jpeg" args="load adas_haptics/ImageCompressor sim_manager --no-bond">
    <remap from="image" to="rear_camera/image_raw"/>
    <param name="rate" value="2.0"/>
    <param name="scale" value="0.5"/>
    <param name="quality" value="75"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="front_camera_jpeg" args="load adas_haptics/ImageCompressor sim_manager --no-bond">
    <remap from="image" to="front_camera/image_raw"/>
    <param name="rate" value="2.0"/>
    <param name="scale" value="0.5"/>
    <param name="quality" value="75"/>
  </node>

  <include if="$(arg laser_odom)" file="$(find auriga_bringup)/launch/laser_odom.launch"/>

  <node pkg="nodelet" type="nodelet" name="experiment_monitor" required="$(arg monitor_required)" output="screen"
        args="standalone auriga_bringup/ExperimentMonitor">
    <param name="vehicle_file" value="$(arg plant_vehicle_file)"/>
    <param name="world_file" value="$(arg config)/worlds/$(arg world).yaml"/>
    <param name="direction" value="$(arg direction)"/>
    <param name="max_duration" value="$(arg max_duration)"/>
    <param name="outcome_file" value="$(arg bag_dir)/outcome.json"/>
    <param name="start" value="$(eval 'lane_end' if direction == 'forward' else 'world')"/>
  </node>

  <node if="$(arg record)" pkg="auriga_bringup" type="record_experiment" name="recorder" output="log"
        args="$(arg bag_dir) -O $(arg bag_dir)/run.bag --lz4
              /tf /tf_static /hitch_angles /odom /scan /cmd_vel
              /recorded_pose /laser_odom/odom /laser_odom/pose /laser_odom/status
              /adas/state /wheel/controls /wheel/driver_input /driver/finished
              /ground_truth/base_link /ground_truth/trailer_1 /ground_truth/trailer_2
              /world_markers /experiment/outcome
              /rear_camera/image_raw/compressed /front_camera/image_raw/compressed"/>
</launch>
