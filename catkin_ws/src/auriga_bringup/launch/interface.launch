<!-- Interface PC (paper Figure 4): the driver's wheel, lever and pedal, and a simulated driver
     when there is no person at the wheel.
     roslaunch auriga_bringup interface.launch wheel:=sim driver:=sim direction:=reverse
     roslaunch auriga_bringup interface.launch wheel:=evdev device:=logitech_g29 driver:=none
     roslaunch auriga_bringup interface.launch driver:=keyboard [tty:=$(tty)]   (a person at a keyboard)
     The dashboard (dashboard.launch) starts too unless dashboard:=false. -->
<launch>
  <arg name="config_dir" default="$(find auriga_bringup)/config" doc="the configuration directory (vehicles, worlds, adas, ...)"/>
  <arg name="wheel" default="sim" doc="sim (simulated wheel) | evdev (a real device)"/>
  <arg name="device" default="logitech_g29" doc="mapping in config/adas/devices (evdev only)"/>
  <arg name="wheel_file" default="$(arg config_dir)/adas/wheel.yaml" doc="the haptic wheel's parameters"/>
  <arg name="driver" default="sim"
       doc="sim | unaided | constant | aggressive | noisy | noisy_unaided (simulated drivers, driver_model.h) | none (a person at the wheel) | keyboard (a person at a keyboard: replaces the wheel)"/>
  <arg name="driver_file" default="$(arg config_dir)/adas/driver.yaml" doc="simulated driver's parameters"/>
  <arg name="seed" default="1" doc="simulated driver: the aggressive driver's holds, the noisy driver's hands"/>
  <arg name="tty" default="" doc="keyboard: terminal to read (empty: standard input)"/>
  <arg name="dashboard" default="true" doc="start the driver's dashboard (dashboard.launch)"/>
  <arg name="view" default="" doc="dashboard: auto | front | rear | both (empty: config/adas/dashboard.yaml)"/>
  <arg name="trailers" default="2" doc="dashboard: the rear camera is on trailer_N"/>
  <arg name="rviz" default="false" doc="RViz with config/rviz/driver.rviz"/>
  <arg name="direction" default="reverse" doc="forward | reverse"/>
  <arg name="wheel_deg" default="0.0" doc="constant driver: wheel angle [deg]"/>
  <arg name="pedal" default="0.0" doc="constant driver: pedal [0..1]"/>
  <arg name="start_delay" default="0.5" doc="[s] the simulated driver waits before pressing the pedal"/>
  <arg name="world" default="lane" doc="world name in config/worlds (the dashboard draws its lane)"/>
  <arg name="world_file" default="$(arg config_dir)/worlds/$(arg world).yaml" doc="the world YAML (default: config/worlds/WORLD.yaml)"/>
  <arg name="path_reversed" default="$(eval direction == 'forward')" doc="the dashboard draws the lane from its end (forward runs drive it back)"/>
  <arg name="lead_topic" default="ground_truth/base_link" doc="the leading unit as the driver sees it"/>
  <arg name="manager" default="" doc="load into this running nodelet manager; empty: own manager"/>
  <arg name="start" default="world" doc="start pose of the simulation: world | lane_end"/>
  <arg name="vehicle_file" default="" doc="needed with start:=lane_end"/>

  <arg name="mgr" value="$(eval manager if manager != '' else 'interface_manager')"/>
  <node if="$(eval manager == '')" pkg="nodelet" type="nodelet" name="interface_manager"
        args="manager" output="screen" required="true"/>

  <node unless="$(eval driver == 'keyboard')" pkg="nodelet" type="nodelet" name="haptic_wheel"
        args="load adas_haptics/HapticWheel $(arg mgr) --no-bond"
        output="screen" required="true">
    <param name="backend" value="$(arg wheel)"/>
    <param name="wheel_file" value="$(arg wheel_file)"/>
    <param name="device_file" value="$(arg config_dir)/adas/devices/$(arg device).yaml"/>
  </node>

  <!-- The keyboard is the wheel, lever and pedal (it publishes wheel/controls), in its own
       process so that it owns the terminal. -->
  <node if="$(eval driver == 'keyboard')" pkg="nodelet" type="nodelet" name="keyboard_driver"
        args="standalone adas_haptics/KeyboardDriver" output="screen" required="true">
    <param name="keyboard_file" value="$(arg config_dir)/adas/keyboard.yaml"/>
    <param name="tty" value="$(arg tty)"/>
  </node>

  <include if="$(arg dashboard)" file="$(find auriga_bringup)/launch/dashboard.launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="manager" value="$(arg mgr)"/>
    <arg name="view" value="$(arg view)"/>
    <arg name="trailers" value="$(arg trailers)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>

  <node unless="$(eval driver in ('none', 'keyboard'))" pkg="nodelet" type="nodelet" name="sim_driver"
        args="load adas_haptics/SimDriver $(arg mgr) --no-bond" output="screen" required="true">
    <param name="mode" value="$(arg driver)"/>
    <param name="direction" value="$(arg direction)"/>
    <param name="driver_file" value="$(arg driver_file)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="path_reversed" value="$(arg path_reversed)"/>
    <param name="wheel_deg" value="$(arg wheel_deg)"/>
    <param name="pedal" value="$(arg pedal)"/>
    <param name="start_delay" value="$(arg start_delay)"/>
    <param name="lead_topic" value="$(arg lead_topic)"/>
    <param name="start" value="$(arg start)"/>
    <param name="vehicle_file" value="$(arg vehicle_file)"/>
  </node>
</launch>
