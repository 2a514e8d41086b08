# Sensor-fault test: hitch 2 reads 120 deg from t = 4 s (beyond the sensor's +-90 deg span).
faults:
  hitch_sensors: [{hitch: 2, mode: out_of_range, value_deg: 120.0, start: 4.0}]
