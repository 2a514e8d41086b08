<!-- Common part of the sensor-fault rostests (test/fault_*.test): the simulated vehicle backs up
     under a constant command (wheel 20 deg, pedal 0.5) and the simulator injects the fault of
     test/faults/FAULT.yaml (at t = 4 s, hitch_stuck at 2 s); test_sensor_faults.py measures what the ADAS does. -->
<launch>
  <arg name="fault" doc="required: the fault injected, test/faults/FAULT.yaml"/>
  <arg name="expect" doc="AdasState stop reason expected (-1: no stop)"/>
  <arg name="max_time_to_stop" default="0.3" doc="[s] from the fault to zero speed"/>
  <arg name="max_distance" default="0.3" doc="[m] travelled after the fault"/>
  <arg name="fault_time" default="4.0" doc="[s] as in the fault's YAML"/>
  <arg name="fault_duration" default="-1" doc="[s] as in the fault's YAML (-1: the fault stays)"/>
  <arg name="vehicle" default="auriga_off_off" doc="the vehicle (name in config/vehicles)"/>
  <arg name="adas_file" default="$(find auriga_bringup)/config/adas/adas.yaml" doc="ADAS parameters"/>
  <include file="$(find auriga_bringup)/launch/sim_drive.launch">
    <arg name="vehicle" value="$(arg vehicle)"/>
    <arg name="direction" value="reverse"/>
    <arg name="driver" value="constant"/>
    <arg name="wheel_deg" value="20"/>
    <arg name="pedal" value="0.5"/>
    <arg name="rate" value="2.0"/>
    <arg name="world" value="flat"/>
    <arg name="sim" value="$(find auriga_bringup)/test/faults/$(arg fault).yaml"/>
    <arg name="adas_file" value="$(arg adas_file)"/>
    <!-- the test node sees the run from its first step -->
    <arg name="wait_for_subscribers" value="[/ground_truth/base_link, /ground_truth/trailer_1, /ground_truth/trailer_2]"/>
  </include>
  <test test-name="fault_$(arg fault)" pkg="auriga_bringup" type="test_sensor_faults.py" time-limit="120">
    <param name="fault" value="$(arg fault)"/>
    <param name="fault_time" value="$(arg fault_time)"/>
    <param name="fault_duration" value="$(arg fault_duration)"/>
    <param name="observe" value="5.0"/>
    <param name="expect_reason" value="$(arg expect)"/>
    <param name="max_time_to_stop" value="$(arg max_time_to_stop)"/>
    <param name="max_distance" value="$(arg max_distance)"/>
  </test>
</launch>
