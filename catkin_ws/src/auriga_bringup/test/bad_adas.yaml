# Deliberately invalid: max_speed must be in (0, 10] m/s.
adas:
  max_speed: -0.5
