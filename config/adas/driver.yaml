# Simulated driver (adas_haptics/SimDriver), human-like limits.
driver:
  reaction_delay: 0.25  # [s] perception to action
  lookahead: 2.5        # [m] pure-pursuit look-ahead on the lane centre
  max_torque: 0.6       # [N m] strongest push on the wheel
  torque_rate: 10.0     # [N m/s]
  arm_stiffness: 0.2    # [N m/rad] the arm around the wanted wheel angle
  arm_damping: 0.015    # [N m s/rad] (with the 10-20 ms loop delay, stiffer arms oscillate)
  cruise_pedal: 0.6     # [0..1] on straights
  turn_pedal: 0.35      # [0..1] at full lock
  start_delay: 0.5      # [s] pedal up at the start (lane experiments: 5 s, see lane_experiment.launch)
  end_distance: 0.5     # [m] pedal released this far before the end of the lane
  # driver:=aggressive -- a driver who tries to break it: full torque lock to lock (the wheel's own
  # dynamics set the speed, ~1000 deg/s), each lock held for a random time drawn from ~seed
  aggressive_hold_min: 0.5   # [s]
  aggressive_hold_max: 8.0   # [s]
  aggressive_pedal: 1.0      # [0..1]
  # driver:=noisy | noisy_unaided -- the lane-following driver with a human's imperfections
  noise_deg: 4.0        # [deg] std of the hands' wander around the wanted wheel angle
  noise_time: 0.8       # [s] its correlation time
  overshoot: 0.5        # overshoot of a change of the wanted angle, as a fraction of the change
  overshoot_time: 0.6   # [s] how fast the overshoot fades
