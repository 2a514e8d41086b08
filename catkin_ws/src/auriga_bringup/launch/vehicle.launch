<!-- Vehicle computer (paper Figure 4): the ADAS transform next to the motor interface.
     roslaunch auriga_bringup vehicle.launch vehicle:=auriga_off_on [assist:=false] [manager:=NAME] -->
<launch>
  <arg name="vehicle" default="auriga_off_on" doc="vehicle name in config/vehicles, or a path to a YAML"/>
  <arg name="config_dir" default="$(find auriga_bringup)/config" doc="the configuration directory (vehicles, worlds, adas, ...)"/>
  <arg name="vehicle_file" default="$(arg config_dir)/vehicles/$(arg vehicle).yaml" doc="the vehicle YAML (default: config/vehicles/VEHICLE.yaml)"/>
  <arg name="adas_file" default="$(arg config_dir)/adas/adas.yaml" doc="ADAS parameters"/>
  <arg name="assist" default="true" doc="false: unaided baseline, the wheel steers the tractor"/>
  <arg name="manager" default="" doc="load into this running nodelet manager; empty: standalone"/>

  <node if="$(eval manager == '')" pkg="nodelet" type="nodelet" name="adas_transform"
        args="standalone adas_haptics/AdasTransform" output="screen" required="true">
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="adas_file" value="$(arg adas_file)"/>
    <param name="assist" value="$(arg assist)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="adas_transform"
        args="load adas_haptics/AdasTransform $(arg manager) --no-bond" output="screen" required="true">
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
    <param name="adas_file" value="$(arg adas_file)"/>
    <param name="assist" value="$(arg assist)"/>
  </node>
</launch>
