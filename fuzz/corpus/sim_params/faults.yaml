simulation: {step: 0.002, real_time_factor: 0, clock_period: 0.002, seed: 7, duration: 10, initial_hitch_angles: [5.0, -3.0]}
laser: {resolution: 1.0, rate: 75}
faults:
  noise_scale: 0
  dropout: {odom: 0.1, hitch_angles: 0.2, scan: 0.0, cameras: 1}
  hitch_sensors:
    - {hitch: 2, mode: nan, start: 3.0}
    - {hitch: 1, mode: stuck, start: 0}
rear_camera: {enabled: false, pan: 10, zoom: 2, width: 320, height: 240}
