<!-- Benchmark (make bench): wheel reading -> /cmd_vel through the ADAS transform, wall time.
     mode:=nodelet  probe and ADAS in one nodelet manager (intra-process, no serialisation)
     mode:=process  probe and ADAS as separate processes (TCP over loopback) -->
<launch>
  <arg name="mode" default="nodelet" doc="nodelet (probe and ADAS in one manager) | process (separate processes, TCP)"/>
  <arg name="out_file" default="/tmp/bench_latency_$(arg mode).txt" doc="where the latency samples are written"/>
  <arg name="samples" default="300" doc="wheel readings measured"/>
  <arg name="config" value="$(find auriga_bringup)/config"/>
  <group if="$(eval mode == 'nodelet')">
    <node pkg="nodelet" type="nodelet" name="bench_manager" args="manager" required="true"/>
    <include file="$(find auriga_bringup)/launch/vehicle.launch">
      <arg name="vehicle" value="auriga_off_off"/>
      <arg name="manager" value="bench_manager"/>
    </include>
    <node pkg="nodelet" type="nodelet" name="probe" args="load adas_haptics/LatencyProbe bench_manager --no-bond" required="true">
      <param name="out_file" value="$(arg out_file)"/>
      <param name="samples" value="$(arg samples)"/>
      <param name="label" value="nodelets in one manager"/>
    </node>
  </group>
  <group if="$(eval mode == 'process')">
    <include file="$(find auriga_bringup)/launch/vehicle.launch">
      <arg name="vehicle" value="auriga_off_off"/>
    </include>
    <node pkg="nodelet" type="nodelet" name="probe" args="standalone adas_haptics/LatencyProbe" required="true">
      <param name="out_file" value="$(arg out_file)"/>
      <param name="samples" value="$(arg samples)"/>
      <param name="label" value="separate processes"/>
    </node>
  </group>
</launch>
