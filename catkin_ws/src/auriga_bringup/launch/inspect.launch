<!-- RViz offline inspection of an experiment bag:
     roslaunch auriga_bringup inspect.launch bag:=bags/<experiment>/run.bag [vehicle:=auriga_off_on]
       [start:=0] [duration:=0] [rate:=1] [rviz:=true]
     Plays the bag with its clock; RViz shows the robot model from the bag's TF, the path of every
     unit, the scans, the cones, both cameras (decompressed from the bag's JPEG copies) and the
     current limits as text. -->
<launch>
  <arg name="bag" default="" doc="required: the bag to inspect"/>
  <arg name="vehicle" default="auriga_off_on" doc="the bag's vehicle (for the robot model)"/>
  <arg name="trailers" default="2" doc="number of trailers of the bag's vehicle (the rear camera is on trailer_N)"/>
  <arg name="start" default="0" doc="[s] into the bag"/>
  <arg name="duration" default="0" doc="[s] to play, 0 = to the end"/>
  <arg name="rate" default="1.0" doc="playback rate (real-time factor)"/>
  <arg name="rviz" default="true" doc="start RViz"/>
  <arg name="rviz_config" default="$(find auriga_bringup)/config/rviz/inspect.rviz" doc="the RViz configuration"/>
  <arg name="config" value="$(find auriga_bringup)/config"/>
  <arg name="until" value="$(eval '-u ' + str(duration) if float(duration) > 0 else '')"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description"
         command="rosrun auriga_trailers make_urdf $(arg config)/vehicles/$(arg vehicle).yaml $(arg config)/sim/default.yaml"/>

  <node pkg="rosbag" type="play" name="player" output="screen" required="true"
        args="--clock -r $(arg rate) -s $(arg start) $(arg until) --keep-alive $(arg bag)"/>

  <!-- The fixed joints of the robot model again on /tf_static: rosbag play latches only the last
       /tf_static message of the bag, so late subscribers would miss robot_state_publisher's. Its
       /tf (the hitch joints) is already in the bag and goes nowhere here. -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="static_model">
    <remap from="joint_states" to="hitch_angles"/>
    <remap from="tf" to="inspect/unused_tf"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="inspect_manager" args="manager"/>
  <node pkg="nodelet" type="nodelet" name="rear_playback" args="load adas_haptics/ImageDecompressor inspect_manager --no-bond">
    <remap from="image/compressed" to="rear_camera/image_raw/compressed"/>
    <remap from="image" to="rear_camera/image_playback"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="front_playback" args="load adas_haptics/ImageDecompressor inspect_manager --no-bond">
    <remap from="image/compressed" to="front_camera/image_raw/compressed"/>
    <remap from="image" to="front_camera/image_playback"/>
  </node>
  <node pkg="auriga_bringup" type="inspect_overlay" name="inspect_overlay">
    <param name="trailers" value="$(arg trailers)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
