# Sensor-fault test: no /hitch_angles at all from t = 4 s for 2 s (a cable, a crashed driver).
faults:
  outages: [{sensor: hitch_angles, start: 4.0, duration: 2.0}]
