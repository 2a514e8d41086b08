# Sensor-fault test: odometry silent 4-6 s, the laser 6-8 s. The ADAS does not use them: it
# must keep driving (laser_odom's fallbacks are tested in laser_odom).
faults:
  outages: [{sensor: odom, start: 4.0, duration: 2.0}, {sensor: scan, start: 6.0, duration: 2.0}]
