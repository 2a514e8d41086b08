# Simulator parameters of test/record_full_rate.test: every sensor at its full rate (the rest as in
# config/sim/default.yaml). LMS 200 in its fastest mode (1 deg, 181 beams, 75 Hz); both cameras at
# their configured size (640x480) and rate; odometry 33 Hz, hitch angles and ground truth 100 Hz.
laser:
  resolution: 1
  rate: 75.0
front_camera:
  rate: 12.0
rear_camera:
  rate: 12.0
