# Sensor-fault test: hitch 1 reads NaN from t = 4 s (a broken wire the driver reports as NaN).
faults:
  hitch_sensors: [{hitch: 1, mode: nan, start: 4.0}]
