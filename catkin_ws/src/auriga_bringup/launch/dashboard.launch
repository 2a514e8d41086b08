<!-- The driver's dashboard (paper Figures 2 and 5): camera of the current direction + overlays on
     dashboard/image (raw; JPEG copies on dashboard/image/compressed), predicted path on
     dashboard/predicted_path.
     roslaunch auriga_bringup dashboard.launch [view:=auto|front|rear|both] [trailers:=2]
               [manager:=NAME] [rviz:=true] -->
<launch>
  <arg name="config_dir" default="$(find auriga_bringup)/config" doc="the configuration directory (vehicles, worlds, adas, ...)"/>
  <arg name="dashboard_file" default="$(arg config_dir)/adas/dashboard.yaml" doc="the dashboard's parameters"/>
  <arg name="view" default="" doc="auto | front | rear | both (empty: the file's)"/>
  <arg name="trailers" default="2" doc="the rear camera is on trailer_N"/>
  <arg name="manager" default="" doc="load into this running nodelet manager; empty: standalone"/>
  <arg name="rviz" default="false" doc="RViz with config/rviz/driver.rviz"/>
  <arg name="compressed" default="true"
       doc="JPEG copies on dashboard/image/compressed (lazy), as compressed_image_transport would"/>
  <arg name="compressed_rate" default="10.0" doc="[Hz] at most"/>

  <node pkg="nodelet" type="nodelet" name="dashboard" output="screen" required="true"
        args="$(eval 'load adas_haptics/Dashboard ' + manager + ' --no-bond' if manager != '' else 'standalone adas_haptics/Dashboard')">
    <param name="dashboard_file" value="$(arg dashboard_file)"/>
    <param name="view" value="$(arg view)"/>
    <param name="front_unit_frame" value="base_link"/>
    <param name="rear_unit_frame" value="trailer_$(arg trailers)"/>
  </node>

  <!-- Debian 12 has no compressed_image_transport plugin: the ImageCompressor nodelet writes the
       same sensor_msgs/CompressedImage ("bgr8; jpeg compressed bgr8") on dashboard/image/compressed,
       composing the dashboard only while someone listens. -->
  <node if="$(arg compressed)" pkg="nodelet" type="nodelet" name="dashboard_jpeg"
        args="$(eval 'load adas_haptics/ImageCompressor ' + manager + ' --no-bond' if manager != '' else 'standalone adas_haptics/ImageCompressor')">
    <remap from="image" to="dashboard/image"/>
    <param name="rate" value="$(arg compressed_rate)"/>
    <param name="quality" value="80"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="driver_rviz"
        args="-d $(arg config_dir)/rviz/driver.rviz"/>
</launch>
