# The aggressive driver of the envelope rostests (aggressive_reverse_*.test): each lock held 8 to
# 12 s (the holds that took hitch 1 to its limit in the issue's measurement); keys absent here keep
# the defaults of driver_model.h (full torque 0.6 N m, 10 N m/s, pedal up for 0.5 s at the start).
driver:
  aggressive_hold_min: 8.0
  aggressive_hold_max: 12.0
  aggressive_pedal: 1.0
