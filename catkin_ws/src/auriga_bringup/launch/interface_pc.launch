<!-- The interface PC of the two-computer split (paper Figure 4): the driver's wheel, lever and
     pedal, and the dashboard, talking to the vehicle computer's master over the link.
     Start it through rosrun auriga_bringup two_computers.sh (sets ROS_MASTER_URI / ROS_IP):
       rosrun auriga_bringup two_computers.sh interface [wheel:=evdev device:=logitech_g29] [view:=auto]
       rosrun auriga_bringup two_computers.sh interface wheel:=sim driver:=sim      (no person: simulated driver)
     Every node uses the vehicle's simulated clock (/clock over the link): when the link is cut
     the interface's time stops with it, and the vehicle stops on stale wheel/pedal data. -->
<launch>
  <arg name="wheel" default="evdev" doc="evdev (a real wheel) | sim (simulated wheel)"/>
  <arg name="device" default="logitech_g29" doc="mapping in config/adas/devices (evdev only)"/>
  <arg name="driver" default="none" doc="none (a person) | keyboard | sim | unaided | constant"/>
  <arg name="direction" default="reverse" doc="simulated driver: forward | reverse"/>
  <arg name="dashboard" default="true" doc="start the driver's dashboard (dashboard.launch)"/>
  <arg name="view" default="" doc="dashboard: auto | front | rear | both (empty: config/adas/dashboard.yaml)"/>
  <arg name="trailers" default="2" doc="dashboard: the rear camera is on trailer_N"/>
  <arg name="rviz" default="false" doc="RViz with config/rviz/driver.rviz"/>
  <arg name="sim_time" default="true" doc="the vehicle computer publishes /clock (the simulator)"/>

  <param name="/use_sim_time" value="$(arg sim_time)"/>
  <include file="$(find auriga_bringup)/launch/interface.launch">
    <arg name="wheel" value="$(arg wheel)"/>
    <arg name="device" value="$(arg device)"/>
    <arg name="driver" value="$(arg driver)"/>
    <arg name="direction" value="$(arg direction)"/>
    <arg name="dashboard" value="$(arg dashboard)"/>
    <arg name="view" value="$(arg view)"/>
    <arg name="trailers" value="$(arg trailers)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
