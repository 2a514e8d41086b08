# Sensor-fault test: the draw-wire sensor of hitch 2 sticks at its last reading at t = 4 s, while the hitch angles still build up.
faults:
  hitch_sensors: [{hitch: 2, mode: stuck, start: 4.0}]
