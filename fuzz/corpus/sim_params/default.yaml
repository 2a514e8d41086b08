simulation:
  step: 0.001
  real_time_factor: 1.0
  clock_period: 0.001
  seed: 1
  cmd_timeout: 0.2
  ground_truth_period: 0.01
  duration: 0.0
odometry:
  period: 0.03
  tick_distance: 0.0005
  scale_error_std: 0.005
  track_width_error_std: 0.01
  speed_noise_std: 0.005
  reported_v_std: 0.02
  reported_w_std: 0.05
  reported_position_drift: 0.05
  reported_heading_drift: 0.1
hitch_sensors:
  period: 0.01
  front_arm: 0.15
  rear_arm: 0.15
  lateral: 0.15
  length_noise_std: 0.0002
  resolution: 0.0001
laser:
  mount_forward: 0.0
  mount_height: 0.35
  resolution: 0.5
  rate: 37.5
  range_min: 0.05
  range_max: 80.0
  range_noise_std: 0.01
  range_resolution: 0.01
  invalid_probability: 0.0005
  see_vehicle: true
front_camera:
  rate: 12.0
rear_camera:
  rate: 12.0
faults:
  noise_scale: 1.0
  dropout: {odom: 0.0, hitch_angles: 0.0, scan: 0.0, cameras: 0.0}
  hitch_sensors: []
