# Camera cross-check test (camera_hitch.test): the draw-wire sensor of hitch 2 sticks at its last
# reading at t = 2 s while the hitch angles still build up; the hitch cameras (defaults of
# config/sim/default.yaml's hitch_cameras) keep seeing the markers.
faults:
  hitch_sensors: [{hitch: 2, mode: stuck, start: 2.0}]
