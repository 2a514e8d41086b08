# The link between the interface PC and the vehicle computer (paper Figure 4: a wireless link).
# Read by `rosrun auriga_bringup two_computers.sh`, which sets ROS_MASTER_URI and ROS_IP from it on each computer.
# The vehicle computer runs the master. ROS 1 nodes bind their XML-RPC and TCPROS ports on every
# address of the computer; scripts/ros_firewall.sh limits them to `interface` (and loopback).
vehicle_computer:
  address: 192.168.50.1     # ROS_IP of the vehicle computer; the master listens here
  interface: wlan0          # its link interface (the only one ROS traffic may arrive on)
interface_pc:
  address: 192.168.50.2     # ROS_IP of the interface PC
master_port: 11311
