# Simulator parameters of laser_odom's sensor-outage rostest (test/sensor_outages.test); the rest
# as in config/sim/default.yaml. The laser is silent for 3 s from t = 6 s, odometry (/odom and its
# TF odom -> base_link) for 3 s from t = 14 s of simulated time. No cameras: laser_odom does not
# use them, and rendering them is most of the simulator's work.
front_camera: {enabled: false}
rear_camera: {enabled: false}
faults:
  outages: [{sensor: scan, start: 6.0, duration: 3.0}, {sensor: odom, start: 14.0, duration: 3.0}]
