<!-- The driver's dashboard (paper Figures 2 and 5): camera of the current direction + overlays on
     dashboard/image (image_transport: raw and compressed), predicted path on
     dashboard/predicted_path.
     roslaunch adas_haptics dashboard.launch [view:=auto|front|rear|both] [trailers:=2]
               [manager:=NAME] [rviz:=true] -->
<launch>
  <arg name="config_dir" default="$(find auriga_trailers)/../../../config"/>
  <arg name="dashboard_file" default="$(arg config_dir)/adas/dashboard.yaml"/>
  <arg name="view" default="" doc="auto | front | rear | both (empty: the file's)"/>
  <arg name="trailers" default="2" doc="the rear camera is on trailer_N"/>
  <arg name="manager" default="" doc="load into this running nodelet manager; empty: standalone"/>
  <arg name="rviz" default="false" doc="RViz with config/rviz/driver.rviz"/>

  <node pkg="nodelet" type="nodelet" name="dashboard" output="screen" required="true"
        args="$(eval 'load adas_haptics/Dashboard ' + manager if manager != '' else 'standalone adas_haptics/Dashboard')">
    <param name="dashboard_file" value="$(arg dashboard_file)"/>
    <param name="view" value="$(arg view)"/>
    <param name="front_unit_frame" value="base_link"/>
    <param name="rear_unit_frame" value="trailer_$(arg trailers)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="driver_rviz"
        args="-d $(arg config_dir)/rviz/driver.rviz"/>
</launch>
